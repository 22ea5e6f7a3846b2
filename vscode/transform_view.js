// The Transform view: a webview that draws the value of one expression (a matrix, a
// projection, a quaternion, a 2D transform, or a whole array of them) with three.js.
//
// Its data comes through the debug session itself: the DAP `evaluate` request in the `repl`
// context runs `matrix EXPR --json` (or `matrix scan EXPR --json`), with the prefix each
// adapter wants for a debugger command.  It follows the debugger: at each change of the
// focused stack frame (each stop, each frame picked in the Call Stack) it asks again.
// Whatever goes wrong -- no printers, no matrix, a timeout, a session that ended -- is one
// line in the view, never an exception in the extension host.
'use strict';

const crypto = require('crypto');
const vscode = require('vscode');

const VIEW_TYPE = 'matrixPrinters.transformView';
// a scan of more elements is sampled (every k-th element, and every anomaly): the view draws
// about this many points
const MAX_POINTS = 200000;

// How each adapter runs a debugger command from the `repl` context.
const COMMAND_PREFIX = {
    'gdb-dap': '',        // GDB's DAP: the repl context is GDB's CLI
    'cppdbg': '-exec ',    // the C/C++ extension
    'lldb-dap': '`',       // lldb-dap / lldb-vscode: a backquote escapes to LLDB's commands
    'lldb-vscode': '`',
};

// CodeLLDB takes its console's input as commands unless lldb.consoleMode is "evaluate"; then a
// command is prefixed "/cmd ".
function codeLldbPrefix() {
    const mode = vscode.workspace.getConfiguration('lldb').get('consoleMode', 'commands');
    return mode === 'evaluate' ? '/cmd ' : '';
}

const NO_PRINTERS = 'The debugger has no matrix-printers loaded: turn on the setting ' +
    'matrixPrinters.enabled and restart the session, or load them yourself ' +
    '(GDB: source …/gdb_printers/load.py; LLDB: command script import …/lldb_formatters).';
const UNKNOWN_COMMAND = /undefined command|is not a valid command|unknown command|invalid command/i;

// How long the view waits for one answer (the setting matrixPrinters.transformView.timeout).
function timeoutMs() {
    const seconds = vscode.workspace.getConfiguration('matrixPrinters')
        .get('transformView.timeout', 60);
    return Math.max(Number(seconds) || 60, 0.001) * 1000;
}

function commandLine(session, text) {
    const prefix = session.type === 'lldb' ? codeLldbPrefix() : COMMAND_PREFIX[session.type];
    return (prefix === undefined ? '' : prefix) + text;
}

function withTimeout(promise, ms, what) {
    let timer;
    const timeout = new Promise((resolve, reject) => {
        timer = setTimeout(() => reject(new Error(what + ' timed out after ' + ms / 1000 +
                                                   ' s')), ms);
    });
    return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

// The JSON documents in a command's output, one a line (GDB's DAP and lldb-dap return a
// command's output as the evaluate result; `matrix scan --json` prints JSON Lines).
function documentsIn(text) {
    const start = text.indexOf('{');
    if (start < 0) {
        return null;
    }
    try {
        return [JSON.parse(text.slice(start))];
    } catch (error) {
        // JSON Lines, or lines around the document
    }
    const documents = [];
    for (const line of text.split('\n')) {
        const trimmed = line.trim();
        if (trimmed.startsWith('{')) {
            try {
                documents.push(JSON.parse(trimmed));
            } catch (error) {
                return null;
            }
        }
    }
    return documents.length ? documents : null;
}

// Run one `matrix ...` command; {documents} or {line} (what to say instead of a picture).
async function runCommand(session, frameId, text, ms) {
    let result;
    const asked = Date.now();
    try {
        const body = await withTimeout(session.customRequest('evaluate', {
            expression: commandLine(session, text), context: 'repl', frameId }), ms,
        'the debugger\'s answer to "' + text + '"');
        result = String(body && body.result || '');
    } catch (error) {
        const message = String(error && error.message || error);
        return { line: UNKNOWN_COMMAND.test(message) ? NO_PRINTERS : message.split('\n')[0] };
    }
    const answered = Date.now();
    const documents = documentsIn(result);
    if (documents) {
        return { documents, evaluateMs: answered - asked, parseMs: Date.now() - answered,
                 bytes: result.length };
    }
    if (UNKNOWN_COMMAND.test(result)) {
        return { line: NO_PRINTERS };
    }
    return { line: result.trim().split('\n')[0] || 'no answer from the debugger' };
}

function focusedFrame(session) {
    const item = vscode.debug.activeStackItem;
    if (item && item.session && item.session.id === session.id && item.frameId !== undefined) {
        return item.frameId;
    }
    return undefined;
}

// A scan's JSON Lines (matrix-scan/2), in the few flat arrays the view draws from: a point
// for each element in the chunks' translations (every step-th element) and for each anomaly
// (any kind but affine, any flag) wherever it is; an anomaly with no translation to draw is
// "unplaced".  Points and indices are typed arrays: VS Code passes them to the webview as
// bytes, not as JSON text of a million numbers.
function compactScan(documents) {
    const out = { header: null, summary: null, marker: null, positions: null, indices: null,
                  anomalies: [], unplaced: [], step: 1 };
    const chunks = documents.filter((line) => line.line === 'chunk');
    const room = chunks.reduce((sum, line) => sum + (line.translations || []).length / 3 +
                               line.anomalies.length, 0);
    const positions = new Float32Array(3 * room);
    const indices = new Uint32Array(room);
    let points = 0;
    const place = (index, x, y, z, anomaly) => {
        if (![x, y, z].every((v) => typeof v === 'number')) {
            if (anomaly) {
                out.unplaced.push(index);
            }
            return;
        }
        positions[3 * points] = x;
        positions[3 * points + 1] = y;
        positions[3 * points + 2] = z;
        indices[points] = index;
        if (anomaly) {
            out.anomalies.push(points);
        }
        points += 1;
    };
    for (const line of documents) {
        if (line.line !== 'chunk') {
            out[line.line] = line;
            continue;
        }
        const step = line.step || 1;
        out.step = step;
        const start = Math.ceil(line.first / step) * step;
        const anomalous = new Set(line.anomalies.map((anomaly) => anomaly.index));
        const t = line.translations || [];
        for (let at = 0; at < t.length; at += 3) {
            const index = start + (at / 3) * step;
            if (!anomalous.has(index)) {
                place(index, t[at], t[at + 1], t[at + 2], false);
            }
        }
        for (const anomaly of line.anomalies) {
            const [x, y, z] = Array.isArray(anomaly.translation) ? anomaly.translation : [];
            place(anomaly.index, x, y, z === undefined && x !== undefined ? 0 : z, true);
        }
    }
    out.positions = positions.slice(0, 3 * points);
    out.indices = indices.slice(0, points);
    return out;
}

// The note of a sampled scan: what the points are of.
function sampledNote(scan) {
    if (!scan.header || scan.step <= 1) {
        return null;
    }
    return 'a sample of ' + scan.header.total + ' elements: one in every ' + scan.step + ' (' +
        (scan.indices.length - scan.anomalies.length) + ' points) and every anomaly (' +
        (scan.anomalies.length + scan.unplaced.length) + '); the counts are of all ' +
        scan.header.total;
}

function isNotMatrix(documents) {
    const reading = documents[0];
    return Boolean(reading && reading.marker && reading.kind === null && !reading.matrix &&
                   reading.marker.kind === 'not-a-matrix');
}

class TransformView {
    constructor(extensionUri) {
        this.extensionUri = extensionUri;
        this.panel = null;
        this.ready = null;
        this.target = null;  // {session, expression, scan}
        this.pending = 0;
        this.runs = new Map();  // session id -> how many times its program stopped or ran on
        this.asking = null;     // what the answer in flight is of: session, stop, frame, expression
    }

    media(...parts) {
        return vscode.Uri.joinPath(this.extensionUri, 'media', ...parts);
    }

    open() {
        if (this.panel) {
            this.panel.reveal(undefined, true);
            return;
        }
        const panel = vscode.window.createWebviewPanel(VIEW_TYPE, 'Transform View',
            { viewColumn: vscode.ViewColumn.Beside, preserveFocus: true },
            { enableScripts: true, retainContextWhenHidden: true,
              localResourceRoots: [this.media()] });
        this.panel = panel;
        this.ready = new Promise((resolve) => {
            panel.webview.onDidReceiveMessage((message) => {
                if (message && message.type === 'ready') {
                    resolve();
                } else {
                    this.received(message);
                }
            });
        });
        panel.webview.html = this.html(panel.webview);
        panel.onDidDispose(() => {
            if (this.panel === panel) {
                this.panel = null;
                this.target = null;
            }
        });
    }

    html(webview) {
        const nonce = crypto.randomBytes(16).toString('base64');
        const uri = (...parts) => webview.asWebviewUri(this.media(...parts)).toString();
        const csp = ["default-src 'none'", 'img-src ' + webview.cspSource + ' data:',
                     'style-src ' + webview.cspSource,
                     "script-src 'nonce-" + nonce + "' " + webview.cspSource].join('; ');
        return '<!DOCTYPE html><html><head><meta charset="utf-8">' +
            '<meta http-equiv="Content-Security-Policy" content="' + csp + '">' +
            '<link rel="stylesheet" href="' + uri('view.css') + '">' +
            '</head><body><div id="matrix-view">' +
            '<div id="picture"></div><div id="side"><div id="toolbar">' +
            '<button id="fit" type="button">Fit</button> ' +
            '<button id="camera" type="button">As camera</button></div>' +
            '<div id="title"></div><div id="line"></div><pre id="numbers"></pre></div></div>' +
            '<script nonce="' + nonce + '" type="module" src="' + uri('view.js') +
            '"></script></body></html>';
    }

    async post(message) {
        const panel = this.panel;
        if (panel) {
            await this.ready;
            panel.webview.postMessage(message);
        }
    }

    say(line) {
        return this.post({ type: 'line', text: line });
    }

    // Show EXPRESSION of SESSION; it is read again at each stop.
    async show(session, expression) {
        this.open();
        if (!session) {
            await this.say('No debug session: start one, stop, and show an expression.');
            return;
        }
        this.target = { session, expression, scan: null };
        await this.refresh(true, Date.now());
    }

    async refresh(fresh, stoppedAt) {
        const target = this.target;
        if (!target || !this.panel) {
            return;
        }
        const frameId = focusedFrame(target.session);
        // VS Code may focus the same frame of one stop more than once: the answer in flight
        // is the answer then (a second scan of a big vector would double the wait)
        const asking = [target.session.id, this.runs.get(target.session.id) || 0, frameId,
                        target.expression].join('|');
        if (!fresh && asking === this.asking) {
            return;
        }
        this.asking = asking;
        const ticket = ++this.pending;
        try {
            await this.ask(target, ticket, frameId, fresh, stoppedAt);
        } finally {
            if (this.asking === asking) {
                this.asking = null;
            }
        }
    }

    async ask(target, ticket, frameId, fresh, stoppedAt) {
        this.post({ type: 'busy', text: 'reading ' + target.expression + '…' })
            .catch(() => undefined);
        let answer = null;
        if (target.scan !== true) {
            answer = await runCommand(target.session, frameId,
                                      'matrix ' + target.expression + ' --json', timeoutMs());
            if (target.scan === null && answer.documents && isNotMatrix(answer.documents)) {
                const scanned = await this.scan(target, frameId);
                if (scanned.documents && !scanned.documents.some((line) => line.line === 'marker')) {
                    target.scan = true;
                    answer = scanned;
                }
            } else if (target.scan === null && answer.documents) {
                target.scan = false;
            }
        } else {
            answer = await this.scan(target, frameId);
        }
        if (ticket !== this.pending || target !== this.target) {
            return;  // a later stop asked again meanwhile
        }
        if (answer.line) {
            await this.say(answer.line);
            return;
        }
        const parsed = Date.now();
        const reading = target.scan ? compactScan(answer.documents) : answer.documents[0];
        await this.post({ type: target.scan ? 'scan' : 'matrix', expression: target.expression,
                          reading, sampled: target.scan ? sampledNote(reading) : null, fresh,
                          stoppedAt, fetchMs: Date.now() - stoppedAt,
                          stages: { evaluateMs: answer.evaluateMs, bytes: answer.bytes,
                                    parseMs: answer.parseMs + Date.now() - parsed },
                          sentAt: Date.now() });
    }

    // A scan of every element, whose records give every k-th element's translation (about
    // MAX_POINTS of them) and every anomaly's: more points would be more than a webview
    // draws, and a document of hundreds of megabytes.  The counts are of all elements.
    scan(target, frameId) {
        return runCommand(target.session, frameId, 'matrix scan ' + target.expression +
                          ' --sample ' + MAX_POINTS + ' --json', timeoutMs());
    }

    // The webview asks for one element of the scanned array (a click on its point).
    async received(message) {
        const target = this.target;
        if (!message || !target || message.type !== 'pick') {
            return;
        }
        const index = Number(message.index);
        const expression = target.expression + '[' + index + ']';
        const answer = await runCommand(target.session, focusedFrame(target.session),
                                        'matrix ' + expression + ' --json', timeoutMs());
        await this.post({ type: 'picked', index, expression,
                          reading: answer.documents ? answer.documents[0] : null,
                          line: answer.line || null });
    }

    // The program of SESSION stopped or went on (a DAP `stopped` or `continued` event).
    ran(session) {
        this.runs.set(session.id, (this.runs.get(session.id) || 0) + 1);
    }

    stopped(session) {
        if (this.target && this.target.session.id === session.id) {
            this.refresh(false, Date.now()).catch((error) => this.say(String(error)));
        }
    }

    ended(session) {
        if (this.target && this.target.session.id === session.id) {
            this.target = null;
            this.say('The debug session ended: the view shows what it read last.');
        }
    }
}

// The expression a Variables or Watch context menu hands the command.
function expressionOf(context) {
    if (typeof context === 'string') {
        return context;
    }
    if (!context) {
        return null;
    }
    const variable = context.variable || context;
    const expression = variable.evaluateName || variable.expression || variable.name;
    return typeof expression === 'string' ? expression : null;
}

function register(context) {
    const view = new TransformView(context.extensionUri);
    const show = async (argument) => {
        let expression = expressionOf(argument);
        if (!expression) {
            expression = await vscode.window.showInputBox({
                prompt: 'Expression to show in the Transform View (a matrix, or an array of them)' });
        }
        if (expression) {
            await view.show(vscode.debug.activeDebugSession, expression.trim());
        }
    };
    context.subscriptions.push(
        vscode.commands.registerCommand('matrixPrinters.showInTransformView', show),
        vscode.commands.registerCommand('matrixPrinters.showTransformView', show),
        vscode.debug.onDidChangeActiveStackItem((item) => {
            if (item && item.session && item.frameId !== undefined) {
                view.stopped(item.session);
            }
        }),
        vscode.debug.onDidTerminateDebugSession((session) => view.ended(session)),
        vscode.debug.registerDebugAdapterTrackerFactory('*', {
            createDebugAdapterTracker(session) {
                return { onDidSendMessage(message) {
                    if (message && message.type === 'event' &&
                        (message.event === 'stopped' || message.event === 'continued')) {
                        view.ran(session);
                    }
                } };
            },
        }));
    return view;
}

module.exports = { register, commandLine, compactScan, documentsIn, expressionOf, runCommand,
                   sampledNote, COMMAND_PREFIX, NO_PRINTERS };
