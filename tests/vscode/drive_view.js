// Drives the Transform view in a real VS Code (code-server, headless Chromium) as a user
// would -- Variables and Watch context menus, the command with an expression, a step, the end
// of the session -- and writes what the view shows as JSON: its state, and the canvas's
// colours around the points the test asks about, where the view's own camera projects them.
// Called by test_view.py:
//   node drive_view.js '{"url": ..., "shots": DIR, "name": ..., "views": [...], ...}'
// Each of job.views: {"how": "variables"|"watch"|"command", "expression": ...,
//   "probes": {NAME: [x, y, z]}, "shot": NAME or null, "pick": [x, y, z] or absent}.
'use strict';

const fs = require('fs');
const { addWatch, dragSash, palette, rowElement, session, shot, sleep, until,
        variablesOfMain } = require('./workbench');

const job = JSON.parse(process.argv[2]);
const WINDOW = 3;  // probe a (2 * WINDOW + 1)^2 pixel square: a line is one pixel wide

async function viewFrame(page) {
    return until('the Transform view', async () => {
        for (const frame of page.frames()) {
            try {
                if (await frame.evaluate(() => typeof window.matrixView === 'object')) {
                    return frame;
                }
            } catch (error) {
                // a frame that went away or is still loading
            }
        }
        return null;
    }, 60000);
}

function viewState(frame) {
    return frame.evaluate(() => window.matrixView.state());
}

// Wait until the view has drawn more than BEFORE updates; its state then.  WATCH (an
// object), when given, gets how the page answered meanwhile: {polls, longestMs} (the longest
// wait for one answer of the view's page) and busy (the line it showed while it waited).
async function nextUpdate(frame, before, what, timeout = 60000, watch = null) {
    return until(what, async () => {
        const asked = Date.now();
        const state = await viewState(frame);
        if (watch) {
            watch.polls = (watch.polls || 0) + 1;
            watch.longestMs = Math.max(watch.longestMs || 0, Date.now() - asked);
            watch.busy = watch.busy || state.busy;
        }
        return state.updates > before ? state : null;
    }, timeout);
}

async function contextMenu(page, row, item) {
    await row.click({ button: 'right' });
    const entry = await page.waitForSelector('::-p-text(' + item + ')', { visible: true,
                                                                           timeout: 15000 });
    // VS Code's menu ignores a click that comes at once after it opens (the right button's
    // own release must not pick an item): hover, let it settle, then click
    await entry.hover();
    await sleep(500);
    await entry.click();
}

async function showByCommand(page, expression) {
    await palette(page, 'Matrix: Show Expression in Transform View');
    await page.waitForSelector('.quick-input-widget input', { visible: true });
    await sleep(300);
    await page.keyboard.type(expression);
    await page.keyboard.press('Enter');
}

async function watchRow(page, expression) {
    await addWatch(page, expression);
    return until('the watch row of ' + expression, () =>
        rowElement(page, '.debug-watch', expression, null), 10000);
}

// Colours around each probe point: [[r, g, b], ...] of the square, with the projection.
async function probe(frame, probes) {
    return frame.evaluate((points, square) => {
        const out = {};
        for (const [name, point] of Object.entries(points)) {
            const at = window.matrixView.project(...point);
            const colours = [];
            for (let dy = -square; dy <= square; ++dy) {
                for (let dx = -square; dx <= square; ++dx) {
                    colours.push(window.matrixView.pixel(at.x + dx, at.y + dy).slice(0, 3));
                }
            }
            out[name] = { at, colours };
        }
        return out;
    }, probes, WINDOW);
}

// The page coordinates of the view's point P (the iframes' offsets added).
async function onPage(frame, point) {
    const at = await frame.evaluate((p) => window.matrixView.project(...p), point);
    let x = at.x;
    let y = at.y;
    const canvas = await frame.evaluate(() => {
        const rect = document.querySelector('canvas').getBoundingClientRect();
        return { x: rect.left, y: rect.top };
    });
    x += canvas.x;
    y += canvas.y;
    for (let current = frame; current.parentFrame(); current = current.parentFrame()) {
        const element = await current.frameElement();
        const box = await element.boundingBox();
        // boundingBox is relative to the main frame already: use the innermost one only
        return { x: x + box.x, y: y + box.y };
    }
    return { x, y };
}

async function show(page, view, before) {
    const started = Date.now();
    if (view.how === 'variables') {
        const row = await until('the row of ' + view.expression, () =>
            rowElement(page, '.debug-variables', view.expression, null), 20000);
        await contextMenu(page, row, 'Show in Transform View');
    } else if (view.how === 'watch') {
        await contextMenu(page, await watchRow(page, view.expression), 'Show in Transform View');
    } else {
        await showByCommand(page, view.expression);
    }
    const frame = await viewFrame(page);
    const watch = {};
    const state = await nextUpdate(frame, before, 'the view of ' + view.expression,
                                   view.timeout || 120000, watch);
    return { frame, state, ms: Date.now() - started, watch };
}

// Step until the view's summary changes (at most KEYS presses of F10); times of the view's
// and the Variables view's updates after the key press that changed it.
async function stepUntilChanged(page, frame, expression) {
    const variablesValue = async () => {
        const row = await rowElement(page, '.debug-variables', expression, null);
        return row ? row.evaluate((element) => {
            const value = element.querySelector('.value');
            return value ? value.textContent : null;
        }) : null;
    };
    let state = await viewState(frame);
    const first = state.summary;
    for (let press = 0; press < 4; ++press) {
        const before = state.updates;
        const shownBefore = await variablesValue();
        const pressed = Date.now();
        await page.keyboard.press('F10');
        let viewMs = null;
        let variablesMs = null;
        await until('the stop after F10', async () => {
            if (viewMs === null) {
                const now = await viewState(frame);
                if (now.updates > before) {
                    viewMs = Date.now() - pressed;
                    state = now;
                }
            }
            if (variablesMs === null) {
                const value = await variablesValue();
                if (value !== null && value !== shownBefore) {
                    variablesMs = Date.now() - pressed;
                }
            }
            return viewMs !== null && (variablesMs !== null || Date.now() - pressed > 10000);
        }, 60000);
        if (state.summary !== first) {
            return { state, viewMs, variablesMs, presses: press + 1 };
        }
        await sleep(500);
    }
    return { state, viewMs: null, variablesMs: null, presses: 4 };
}

async function steps(page, result) {
    await palette(page, 'Matrix Test: Start Debugging');
    await variablesOfMain(page, job.onlyMain);
    result.views = {};
    let updates = 0;
    let frame = null;
    for (const view of job.views) {
        const shown = await show(page, view, updates);
        if (!frame) {  // the first time: a wider view, for the pictures
            const group = await (await page.$$('.editor-group-container'))[1].boundingBox();
            await dragSash(page, group.x, -280);
        }
        frame = shown.frame;
        updates = shown.state.updates;
        await sleep(400);  // the canvas has drawn; let the workbench settle for the picture
        const entry = { state: await viewState(frame), ms: shown.ms, watch: shown.watch };
        if (view.probes) {
            entry.probes = await probe(frame, view.probes);
        }
        if (view.pick) {
            const at = await onPage(frame, view.pick);
            await page.mouse.click(at.x, at.y);
            entry.picked = await until('the picked element', async () => {
                const state = await viewState(frame);
                return state.picked && state.picked.summary ? state.picked : null;
            }, 30000);
            updates = (await viewState(frame)).updates;
        }
        if (view.shot) {
            result.screenshots.push(await shot(page, job, view.shot));
        }
        result.views[view.key || view.expression] = entry;
    }
    if (job.step) {
        const shown = await show(page, { how: 'command', expression: job.step }, updates);
        frame = shown.frame;
        await page.keyboard.down('Shift');
        await page.keyboard.press('F11');  // step out of render, back to main
        await page.keyboard.up('Shift');
        await nextUpdate(frame, shown.state.updates, 'the view after stepping out');
        result.step = await stepUntilChanged(page, frame, job.step);
        await sleep(400);
        result.screenshots.push(await shot(page, job, 'view-step'));
        updates = result.step.state.updates;
    }
    if (job.stepMany) {
        // a whole vector at a stop: from the key press to the view drawn again
        const shown = await show(page, { how: 'command', expression: job.stepMany }, updates);
        frame = shown.frame;
        const pressed = Date.now();
        await page.keyboard.press('F10');
        const state = await nextUpdate(frame, shown.state.updates, 'the view after a step');
        result.stepMany = { state, viewMs: Date.now() - pressed };
        updates = state.updates;
    }
    if (job.timeout) {
        // a debugger that does not answer in time: the view's timeout, shortened
        fs.writeFileSync(job.settings, JSON.stringify(job.timeout.settings));
        await sleep(1500);
        const shown = await show(page, { how: 'command', expression: job.timeout.expression },
                                 updates);
        result.timeout = shown.state;
        updates = shown.state.updates;
        fs.writeFileSync(job.settings, JSON.stringify({}));
        await sleep(1500);
    }
    await page.keyboard.down('Shift');
    await page.keyboard.press('F5');  // stop the session with the view open
    await page.keyboard.up('Shift');
    result.ended = await nextUpdate(frame, updates, 'the view after the session ended');
}

session(job, steps).catch((error) => {
    fs.writeFileSync(job.result, JSON.stringify({ error: String(error && error.stack || error) }));
});
