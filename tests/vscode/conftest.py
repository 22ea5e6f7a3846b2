"""The VS Code tests' code-server: one per test module, with both extensions installed."""

import pytest

import vscode_harness


@pytest.fixture(scope="module")
def code_server(tmp_path_factory):
    if vscode_harness.missing_tools():
        pytest.skip("VS Code test setup not installed (%s): run %s"
                    % (vscode_harness.missing_tools(), vscode_harness.SETUP_HINT))
    home = tmp_path_factory.mktemp("vscode-home")
    vsix = [vscode_harness.package_adapters(str(home / "adapters.vsix")),
            vscode_harness.package_extension(str(home / "matrix-printers.vsix"))]
    server = vscode_harness.CodeServer(str(home), vsix)
    try:
        yield server.start()
    finally:
        server.stop()
