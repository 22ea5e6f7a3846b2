// matrix-printers for VS Code: load the printers bundled in this extension into every C/C++
// debug session, without a launch.json change.
//
// - cppdbg (the C/C++ extension, GDB over GDB/MI): a `setupCommands` entry that sources
//   gdb_printers/load.py (and -enable-pretty-printing when missing);
// - lldb-dap / lldb-vscode and lldb (CodeLLDB): an `initCommands` entry that imports
//   lldb_formatters;
// - gdb-dap (GDB's own DAP interpreter, `gdb -i dap`, contributed here): the printers and
//   libstdc++'s are loaded on GDB's command line (`-iex`), as DAP has no setup commands.
// A configuration that already loads the printers is left as it is; nothing is ever removed.
// The setting matrixPrinters.enabled = false turns all of it off.
'use strict';

const path = require('path');
const vscode = require('vscode');
const transformView = require('./transform_view');

const GDB_MARK = 'gdb_printers';
const LLDB_MARK = 'lldb_formatters';
// where Debian-style systems keep libstdc++'s printers; a GDB that is not the system's (GDB 18
// from a wheel, say) does not auto-load them, and std::vector would show no value text
const SYSTEM_AUTO_LOAD = '/usr/share/gdb/auto-load';

function enabled() {
    return vscode.workspace.getConfiguration('matrixPrinters').get('enabled', true);
}

function quoted(file) {
    return file.includes(' ') ? '"' + file + '"' : file;
}

function lines(bundled) {
    return {
        gdb: 'source ' + quoted(path.join(bundled, 'gdb_printers', 'load.py')),
        lldb: 'command script import ' + quoted(path.join(bundled, 'lldb_formatters')),
    };
}

function mentions(list, mark, text) {
    return (list || []).some((entry) => String(text(entry) || '').includes(mark));
}

// Each returns the configuration with the loading line added, or unchanged.
function withGdbSetup(config, line) {
    const setup = Array.isArray(config.setupCommands) ? config.setupCommands.slice() : [];
    if (mentions(setup, GDB_MARK, (entry) => entry && entry.text)) {
        return config;
    }
    if (!mentions(setup, '-enable-pretty-printing', (entry) => entry && entry.text)) {
        setup.push({ description: 'Enable pretty-printing', text: '-enable-pretty-printing',
                     ignoreFailures: true });
    }
    setup.push({ description: 'matrix-printers', text: line, ignoreFailures: true });
    return Object.assign({}, config, { setupCommands: setup });
}

function withLldbInit(config, line) {
    const init = Array.isArray(config.initCommands) ? config.initCommands.slice() : [];
    const own = (entry) => entry;
    if (mentions(init, LLDB_MARK, own) || mentions(config.preRunCommands, LLDB_MARK, own)) {
        return config;
    }
    init.push(line);
    return Object.assign({}, config, { initCommands: init });
}

function gdbDapArguments(bundled) {
    const args = ['-i', 'dap', '-iex', 'set debuginfod enabled off'];
    if (enabled()) {
        args.push('-iex', 'add-auto-load-scripts-directory ' + SYSTEM_AUTO_LOAD,
                  '-iex', 'add-auto-load-safe-path ' + SYSTEM_AUTO_LOAD,
                  '-iex', lines(bundled).gdb);
    }
    return args;
}

// lldb-vscode 16 writes a value with no value of its own as " " + summary; later lldb-dap
// releases write the summary alone.  The view should not depend on the adapter's age.
function trimLeadingSpace(message) {
    if (!message || message.type !== 'response' || !message.body) {
        return;
    }
    const trim = (text) => (typeof text === 'string' && /^ \S/.test(text) ? text.slice(1) : text);
    if (message.command === 'variables' && Array.isArray(message.body.variables)) {
        for (const variable of message.body.variables) {
            variable.value = trim(variable.value);
        }
    } else if (message.command === 'evaluate') {
        message.body.result = trim(message.body.result);
    }
}

function activate(context) {
    transformView.register(context);
    const bundled = path.join(context.extensionPath, 'bundled');
    const provider = (add) => ({
        resolveDebugConfiguration(folder, config) {
            if (!enabled() || !config || !config.type) {
                return config;
            }
            return add(config);
        },
    });
    const gdb = provider((config) => withGdbSetup(config, lines(bundled).gdb));
    const lldb = provider((config) => withLldbInit(config, lines(bundled).lldb));
    context.subscriptions.push(
        vscode.debug.registerDebugConfigurationProvider('cppdbg', gdb),
        vscode.debug.registerDebugConfigurationProvider('lldb-dap', lldb),
        vscode.debug.registerDebugConfigurationProvider('lldb-vscode', lldb),
        vscode.debug.registerDebugConfigurationProvider('lldb', lldb),
        vscode.debug.registerDebugAdapterDescriptorFactory('gdb-dap', {
            createDebugAdapterDescriptor(session) {
                const gdbPath = session.configuration.gdbPath ||
                    vscode.workspace.getConfiguration('matrixPrinters').get('gdbPath', 'gdb');
                return new vscode.DebugAdapterExecutable(
                    gdbPath, gdbDapArguments(bundled));
            },
        }));
    const tracker = {
        createDebugAdapterTracker() {
            return enabled() ? { onDidSendMessage: trimLeadingSpace } : undefined;
        },
    };
    for (const type of ['lldb-dap', 'lldb-vscode']) {
        context.subscriptions.push(vscode.debug.registerDebugAdapterTrackerFactory(type, tracker));
    }
}

function deactivate() {}

module.exports = { activate, deactivate, withGdbSetup, withLldbInit, gdbDapArguments,
                   trimLeadingSpace };
