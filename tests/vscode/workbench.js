// The workbench as a user drives it, for the VS Code tests' drivers (drive.js, drive_view.js):
// waiting, the tree views' rows, the command palette, the Call Stack, Watch, the Debug Console.
'use strict';

const fs = require('fs');
const path = require('path');

const STEP = 250;

function sleep(ms) {
    return new Promise((resolve) => setTimeout(resolve, ms));
}

async function until(what, probe, timeout = 60000) {
    const deadline = Date.now() + timeout;
    for (;;) {
        const found = await probe();
        if (found) {
            return found;
        }
        if (Date.now() > deadline) {
            throw new Error('timed out waiting for ' + what);
        }
        await sleep(STEP);
    }
}

// The rows a tree view renders now: [{index, level, name, value, text}] (it renders only the
// visible ones; scroll() brings the others in).
function rows(page, view) {
    return page.$$eval(view + ' .monaco-list-rows .monaco-list-row', (elements) => elements.map((row) => {
        const part = (selector) => {
            const found = row.querySelector(selector);
            return found ? found.textContent : null;
        };
        // VS Code writes "raw =" (or "raw:") in the name's span
        const name = part('.name');
        return { index: Number(row.getAttribute('data-index')),
                 level: Number(row.getAttribute('aria-level')),
                 name: name === null ? null : name.replace(/\s*[=:]\s*$/, ''),
                 value: part('.value'), text: row.textContent };
    }));
}

// Every row of a tree view, scrolling it from the top to the bottom.
async function allRows(page, view) {
    const list = await page.$(view + ' .monaco-list');
    const box = await list.boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel({ deltaY: -100000 });
    await sleep(300);
    const seen = new Map();
    for (let turn = 0; turn < 40; ++turn) {
        const before = seen.size;
        for (const row of await rows(page, view)) {
            seen.set(row.index, row);
        }
        if (turn > 0 && seen.size === before) {
            break;
        }
        await page.mouse.wheel({ deltaY: box.height / 2 });
        await sleep(300);
    }
    await page.mouse.wheel({ deltaY: -100000 });
    await sleep(300);
    return [...seen.values()].sort((a, b) => a.index - b.index);
}

async function rowElement(page, view, name, level) {
    const handles = await page.$$(view + ' .monaco-list-rows .monaco-list-row');
    for (const handle of handles) {
        const found = await handle.evaluate((row, wanted) => {
            const label = row.querySelector('.name');
            return label && label.textContent.replace(/\s*[=:]\s*$/, '') === wanted.name &&
                (wanted.level === null || Number(row.getAttribute('aria-level')) === wanted.level);
        }, { name, level });
        if (found) {
            return handle;
        }
    }
    return null;
}

async function shot(page, job, name) {
    const file = path.join(job.shots, job.name + '-' + name + '.png');
    await page.screenshot({ path: file });
    return file;
}

async function palette(page, command) {
    // the palette lists the commands known when it opens: an extension that registers later
    // needs it opened again
    for (let attempt = 0; ; ++attempt) {
        await page.keyboard.down('Control');
        await page.keyboard.down('Shift');
        await page.keyboard.press('KeyP');
        await page.keyboard.up('Shift');
        await page.keyboard.up('Control');
        await page.waitForSelector('.quick-input-widget input', { visible: true });
        await page.keyboard.type(command);
        try {
            await until('"' + command + '" in the command palette', () => page.$$eval(
                '.quick-input-list .monaco-list-row', (found, wanted) =>
                    found.some((row) => row.textContent.includes(wanted)), command), 10000);
            await page.keyboard.press('Enter');
            return;
        } catch (error) {
            if (attempt === 5) {
                throw error;
            }
            await page.keyboard.press('Escape');
            await sleep(2000);
        }
    }
}

// Select frame main in the Call Stack and open its Locals; ONLY_MAIN: a local only main has.
async function variablesOfMain(page, onlyMain) {
    const frame = await until('the call stack to show main', async () => {
        for (const handle of await page.$$('.debug-call-stack .monaco-list-row')) {
            const name = await handle.evaluate((row) => {
                const label = row.querySelector('.stack-frame .expression');
                return label ? label.textContent.trim() : '';
            });
            if (name === 'main' || name.startsWith('main(')) {
                return handle;
            }
        }
        return null;
    }, 120000);
    await frame.click();
    const locals = await until('the Locals scope', async () => {
        for (const handle of await page.$$('.debug-variables .monaco-list-row')) {
            if (await handle.evaluate((row) => /^\s*Locals\s*$/.test(row.textContent))) {
                return handle;
            }
        }
        return null;
    }, 60000);
    await sleep(500);
    if (await locals.evaluate((row) => row.getAttribute('aria-expanded') === 'false')) {
        await locals.click();
    }
    // the frame's locals replace render's (camera, nodes): wait for one only main has
    await until('main\'s locals', () => rowElement(page, '.debug-variables', onlyMain, null),
                60000);
    await sleep(1000);
}

async function hover(page, job, word) {
    const token = await until('"' + word + '" in the editor', async () => {
        for (const handle of await page.$$('.monaco-editor .view-line span span')) {
            // the editor renders lines beyond its viewport too: take one on screen
            if (await handle.evaluate((span, wanted) => {
                const box = span.getBoundingClientRect();
                const seen = document.elementFromPoint(box.x + box.width / 2,
                                                       box.y + box.height / 2);
                return span.textContent === wanted && (seen === span || span.contains(seen));
            }, word)) {
                return handle;
            }
        }
        return null;
    }, 20000);
    const box = await token.boundingBox();
    let text = null;
    for (let attempt = 0; !text; ++attempt) {
        await page.mouse.move(5, 5);
        await page.keyboard.press('Escape');
        await sleep(700);
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2, { steps: 5 });
        try {
            text = await until('the debug hover', () => page.$$eval(
                '.debug-hover-widget', (found) => found.map((widget) => widget.innerText)
                    .filter((shown) => shown.trim()).join('\n')), 8000);
        } catch (error) {
            if (attempt === 4) {
                throw error;
            }
        }
    }
    await shot(page, job, 'hover');
    await page.mouse.move(5, 5);
    await page.keyboard.press('Escape');
    return text;
}

// For the pictures: drag the vertical sash at X by BY pixels (it answers after a hover).
async function dragSash(page, x, by) {
    const sash = await page.$$eval('.monaco-sash.vertical', (found, at) => {
        const boxes = found.map((element) => element.getBoundingClientRect())
            .filter((box) => Math.abs(box.x + box.width / 2 - at) < 8 && box.height > 200);
        return boxes.length ? { x: boxes[0].x + boxes[0].width / 2,
                                y: boxes[0].y + boxes[0].height / 2 } : null;
    }, x);
    if (!sash) {
        return;
    }
    await page.mouse.move(sash.x, sash.y);
    await sleep(800);
    await page.mouse.down();
    for (let step = 1; step <= 12; ++step) {
        await page.mouse.move(sash.x + by * step / 12, sash.y);
        await sleep(30);
    }
    await page.mouse.up();
    await sleep(800);
}

// The sash at the side bar's right edge.
async function widenSideBar(page, by) {
    const bar = await (await page.$('.part.sidebar')).boundingBox();
    await dragSash(page, bar.x + bar.width, by);
}

async function paneHeader(page, title) {
    for (const handle of await page.$$('.pane-header')) {
        if (await handle.evaluate((element, wanted) => new RegExp(wanted, 'i')
            .test(element.textContent), title.source)) {
            return handle;
        }
    }
    return null;
}

async function addWatch(page, expression) {
    const header = await until('the Watch view', () => paneHeader(page, /watch/i));
    const expanded = await header.evaluate((element) =>
        element.getAttribute('aria-expanded') === 'true');
    if (!expanded) {
        await header.click();
    }
    await header.hover();
    const add = await until('Watch\'s Add Expression', () =>
        header.$('.action-label[aria-label="Add Expression"]'));
    await add.click();
    await sleep(300);
    await page.keyboard.type(expression);
    await page.keyboard.press('Enter');
    return until('the watch of ' + expression, async () => {
        const found = (await rows(page, '.debug-watch')).find((row) =>
            row.name === expression && row.value && !/^\s*$/.test(row.value));
        return found ? found.value : null;
    }, 30000);
}

async function debugConsole(page, job, line) {
    await page.keyboard.down('Control');
    await page.keyboard.down('Shift');
    await page.keyboard.press('KeyY');
    await page.keyboard.up('Shift');
    await page.keyboard.up('Control');
    const input = await page.waitForSelector('.repl-input-wrapper .monaco-editor',
                                             { visible: true });
    await input.click();
    await page.keyboard.type(line);
    await page.keyboard.press('Enter');
    const text = await until('the Debug Console\'s answer', async () => {
        const all = await page.$$eval('.repl .monaco-list-row', (found) =>
            found.map((row) => row.textContent));
        const joined = all.join('\n');
        return joined.includes('summary:') ? all : null;
    }, 30000);
    await shot(page, job, 'console');
    return text;
}

// Headless Chromium on code-server's page, the workbench loaded.  WebGL through SwiftShader
// (the Transform view draws with it; there is no GPU).
async function openWorkbench(job) {
    const puppeteer = require(job.puppeteer);
    const browser = await puppeteer.launch({
        executablePath: job.chromium,
        headless: true,
        userDataDir: job.profile,
        args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
               '--disable-background-networking', '--disable-component-update', '--disable-sync',
               '--disable-dev-shm-usage', '--window-size=1400,1000',
               '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
        defaultViewport: { width: 1400, height: 1000 },
    });
    const page = await browser.newPage();
    await page.goto(job.url, { waitUntil: 'domcontentloaded', timeout: 120000 });
    await page.waitForSelector('.monaco-workbench', { timeout: 120000 });
    await page.waitForSelector('.statusbar', { timeout: 120000 });
    await sleep(3000);
    return { browser, page };
}

// Run STEPS(page, result) in a workbench and write RESULT (with the error, if any) to
// job.result, as JSON.
async function session(job, steps) {
    const result = { screenshots: [] };
    let opened = null;
    try {
        opened = await openWorkbench(job);
        await steps(opened.page, result);
    } catch (error) {
        result.error = String(error && error.stack || error);
        try {
            result.screenshots.push(await shot(opened.page, job, 'failure'));
            fs.writeFileSync(path.join(job.shots, job.name + '-failure.html'),
                             await opened.page.content());
        } catch (ignored) {
            // the page is gone; the error says why
        }
    } finally {
        if (opened) {
            await opened.browser.close();
        }
    }
    fs.writeFileSync(job.result, JSON.stringify(result));
}

module.exports = { addWatch, allRows, debugConsole, dragSash, hover, openWorkbench, palette,
                   paneHeader, rowElement, rows, session, shot, sleep, until, variablesOfMain,
                   widenSideBar };
