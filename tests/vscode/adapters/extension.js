// Test only.  What the LLDB DAP extension does for its debug type (run the adapter named by
// `debugAdapterExecutable`), and one command: put a breakpoint on `render` and start the
// workspace's first launch configuration, as a user would with F9 and F5.
'use strict';
const vscode = require('vscode');

function activate(context) {
    context.subscriptions.push(
        vscode.debug.registerDebugAdapterDescriptorFactory('lldb-dap', {
            createDebugAdapterDescriptor(session) {
                return new vscode.DebugAdapterExecutable(
                    session.configuration.debugAdapterExecutable || 'lldb-vscode-16', []);
            },
        }),
        vscode.commands.registerCommand('matrixTest.start', async () => {
            vscode.debug.addBreakpoints([new vscode.FunctionBreakpoint('render')]);
            const folder = vscode.workspace.workspaceFolders[0];
            const launch = vscode.workspace.getConfiguration('launch', folder.uri);
            return vscode.debug.startDebugging(folder, launch.get('configurations')[0].name);
        }));
}

module.exports = { activate, deactivate() {} };
