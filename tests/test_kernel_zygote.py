"""The build's forked kernels (tools/kernel_zygote.py) behave as ordinary kernels.

Each test executes the same notebook in a kernel forked by the zygote and in a kernel started
the ordinary way, and compares what a page would show: outputs, glued figures and numbers, the
kernel rules of the venv (a RuntimeWarning is an error), the working folder and environment.
"""
from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

import nbformat
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import kernel_zygote as kz  # noqa: E402

pytest.importorskip("jupyter_cache")
from jupyter_cache.executors.utils import single_nb_execution  # noqa: E402

CELLS = [
    "import os, sys\nimport numpy as np\nimport pandas as pd\nimport matplotlib.pyplot as plt\n"
    "from myst_nb import glue",
    "fig, ax = plt.subplots(figsize=(2, 1.5), dpi=50)\nax.plot([0, 1], [1, 0])\n"
    "glue('zyg-fig', fig, display=False)\nfig",
    "glue('zyg-num', 3.25)",
    "pd.DataFrame({'a': [1.5, 2.0]})",
    "os.path.basename(os.getcwd()), os.environ.get('ZYGOTE_TEST_VAR'), plt.get_backend()",
    "try:\n    np.float64(1.0) / 0.0\nexcept RuntimeWarning as e:\n    print('raised', e)",
    "try:\n    glue('zyg-nan', float('nan'))\nexcept ValueError as e:\n    print('refused')",
    "type(sys.modules.get('slidercrank.rod.beam')).__name__",
]


def _notebook():
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c) for c in CELLS])
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    return nb


def _outputs(nb):
    out = []
    for cell in nb.cells:
        for o in cell.outputs:
            o = dict(o)
            o.pop("execution_count", None)
            if "data" in o:
                # PNG bytes depend on nothing but the figure; compare their presence and size
                o["data"] = {k: (len(v) if k == "image/png" else v) for k, v in o["data"].items()}
            out.append(o)
    return out


@pytest.fixture(scope="module")
def zygote():
    if not hasattr(os, "fork"):
        pytest.skip("the zygote forks")
    z = kz.Zygote()
    z.start()
    info = z.wait_ready()
    yield z, info
    z.stop()


def _run(tmp_path, km_class=None):
    os.environ["ZYGOTE_TEST_VAR"] = "seen"
    nb = _notebook()
    kw = {"kernel_manager_class": km_class} if km_class else {}
    res = single_nb_execution(nb, cwd=str(tmp_path), timeout=120, allow_errors=False,
                              meta_override=True, **kw)
    assert res.err is None, res.exc_string
    return _outputs(nb)


def test_forked_kernel_shows_what_an_ordinary_kernel_shows(zygote, tmp_path):
    z, info = zygote
    forked = []
    a = _run(tmp_path, kz.kernel_manager_class(z.sock, forked))
    b = _run(tmp_path)
    # the package is already imported in the forked kernel, not in the ordinary one: the last
    # cell tells them apart, everything before it must be the same
    assert a[:-1] == b[:-1]
    assert a[-1]["data"]["text/plain"] == "'module'" and b[-1]["data"]["text/plain"] == "'NoneType'"
    texts = [o.get("text", "") for o in a]
    assert "raised" in "".join(texts) and "refused" in "".join(texts)
    assert any("image/png" in o.get("data", {}) for o in a)
    # the kernel ran in the folder and environment it was given, with the inline backend
    assert "seen" in str(a) and tmp_path.name in str(a) and "inline" in str(a)
    # its CPU time was measured by the zygote when it reaped the kernel
    assert len(forked) == 1 and forked[0].returncode == 0 and 0.0 < forked[0].cpu_s < 30.0
    # the imports were paid once, in the zygote: a forked kernel costs a fraction of that
    assert info["failed"] == [] and forked[0].cpu_s < info["cpu_s"]


def test_forked_kernel_stops_on_a_signal(zygote, tmp_path):
    """A forked kernel is a process of its own: alive until killed, then reaped with the
    signal as its status (the provisioner's kill path)."""
    z, _ = zygote
    conn = tmp_path / "kernel.json"
    pid = kz._request(z.sock, {"op": "spawn", "argv": [sys.executable, "-m", "ipykernel_launcher",
                                                         "-f", str(conn)],
                              "env": dict(os.environ), "cwd": str(tmp_path)})["pid"]
    proc = kz.ForkedProcess(z.sock, pid)
    for _ in range(200):                 # it writes its connection file once it is up
        if conn.exists():
            break
        time.sleep(0.05)
    assert conn.exists() and proc.poll() is None
    assert os.getpgid(pid) == pid        # leader of its own session, as jupyter_client expects
    proc.kill()
    assert proc.wait(timeout=20) == -signal.SIGKILL


def test_only_the_kernel_command_is_forked():
    assert kz._forkable([sys.executable, "-m", "ipykernel_launcher", "-f", "x.json"])
    assert not kz._forkable(["/usr/bin/other-python", "-m", "ipykernel_launcher", "-f", "x.json"])
    assert not kz._forkable([sys.executable, "-m", "some_other_kernel", "-f", "x.json"])


def test_switch_turns_the_zygote_off(monkeypatch):
    monkeypatch.setenv(kz.ENV_SWITCH, "0")
    assert not kz.enabled()
    monkeypatch.setenv(kz.ENV_SWITCH, "1")
    assert kz.enabled() == hasattr(os, "fork")


def test_prepare_builds_every_derivation_once():
    """The zygote's derivations are the ones the solvers look up: after ``prepare`` each cache
    holds its entries, and a solver's lookup returns the very object built there."""
    from slidercrank.pendulum import _derivations, _flow, flow, symbolic

    _derivations.prepare()
    assert symbolic._coefficient_functions.cache_info().currsize >= len(_derivations.VARIANTS)
    before = symbolic._coefficient_functions.cache_info().hits
    assert symbolic._coefficient_functions(1, True) is symbolic._coefficient_functions(1, True)
    assert symbolic._coefficient_functions.cache_info().hits == before + 2
    assert flow.rhs_functions.cache_info().currsize == 1 and _flow.kernels.cache_info().currsize == 1
    assert "slidercrank.pendulum._derivations:prepare" in kz.PREPARE
