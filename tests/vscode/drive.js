// Drives a real VS Code (code-server) in headless Chromium as a user would, and prints what
// its views show, read from the DOM, as one JSON line.  Called by test_vscode.py:
//   node drive.js '{"url": ..., "chromium": ..., "puppeteer": ..., "shots": DIR, "name": ...,
//                   "expand": "raw", "hover": "raw", "watch": [...], "console": "matrix raw"}'
'use strict';

const fs = require('fs');
const { allRows, addWatch, debugConsole, hover, palette, rowElement, rows, session, shot, sleep,
        until, variablesOfMain, widenSideBar } = require('./workbench');

const job = JSON.parse(process.argv[2]);

async function steps(page, result) {
    await palette(page, 'Matrix Test: Start Debugging');
    await variablesOfMain(page, job.expand);
    await widenSideBar(page, 360);
    result.variables = (await allRows(page, '.debug-variables'))
        .map((row) => [row.level, row.name, row.value]);
    result.screenshots.push(await shot(page, job, 'variables'));

    const target = await rowElement(page, '.debug-variables', job.expand, null);
    const level = await target.evaluate((row) => Number(row.getAttribute('aria-level')));
    await target.click();
    await until('the children of ' + job.expand, async () =>
        (await rows(page, '.debug-variables')).some((row) => row.level === level + 1 &&
            row.name === 'translation'), 30000);
    await sleep(500);
    const listed = await allRows(page, '.debug-variables');
    const at = listed.findIndex((row) => row.name === job.expand && row.level === level);
    result.children = [];
    for (const row of listed.slice(at + 1)) {
        if (row.level <= level) {
            break;
        }
        if (row.level === level + 1) {
            result.children.push([row.name, row.value]);
        }
    }
    const list = await (await page.$('.debug-variables .monaco-list')).boundingBox();
    await page.mouse.move(list.x + list.width / 2, list.y + list.height / 2);
    await page.mouse.wheel({ deltaY: -100000 });
    await sleep(800);
    result.screenshots.push(await shot(page, job, 'expanded'));

    result.hover = await hover(page, job, job.hover);
    result.watch = [];
    for (const expression of job.watch) {
        result.watch.push([expression, await addWatch(page, expression)]);
    }
    result.screenshots.push(await shot(page, job, 'watch'));
    result.console = await debugConsole(page, job, job.console);
    await page.keyboard.down('Shift');
    await page.keyboard.press('F5');
    await page.keyboard.up('Shift');
    await sleep(1000);
}

session(job, steps).catch((error) => {
    fs.writeFileSync(job.result, JSON.stringify({ error: String(error && error.stack || error) }));
});
