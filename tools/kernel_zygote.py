"""Notebook kernels forked from one process that has already imported the book's libraries.

Every chapter's kernel imports the same stack before its first result: IPython and ipykernel,
numpy, scipy, pandas, matplotlib, sympy, numba and the ``slidercrank`` package (whose compiled
kernels numba loads from its cache).  Measured on the 2-core development machine, that is about
4 s of CPU per kernel: a third of the CPU of a whole-book build.  ``make book`` therefore starts
one *zygote* process that imports the stack once and then forks a fresh kernel for each page:

* the zygote imports modules and builds the package's symbolic derivations (``PREPARE``: the
  averaged Lagrangian, the generated right-hand sides, the compiled flow module, about 1.5 s that
  every pendulum page paid again); it creates no IPython shell, no ZMQ context, no thread, no
  figure, and computes no result, so each forked kernel starts in the state of a fresh
  interpreter that has run those imports and derivations (neither has a side effect on results);
* the child becomes exactly the kernel the kernel spec would have started: ``python -m
  ipykernel_launcher -f <connection file>`` with the environment and working folder jupyter_client
  gives it (a new session, stdin from ``/dev/null``); IPython's start-up, the venv's kernel
  configuration (``slidercrank._kernel``: RuntimeWarning is an error, glue refuses NaN) and the
  matplotlib inline backend are set up by ipykernel as in any kernel;
* a kernel spec whose command is anything else is launched the ordinary way.

What differs from a kernel started from scratch, and why it does not matter here: the modules
are already in ``sys.modules``; the warning filters that those modules add when imported stand
behind the ones IPython adds when the kernel starts instead of in front of them (the only such
IPython filter that concerns a RuntimeWarning ignores one message of the trio library, which the
book does not use); numpy's legacy global random state and Python's hash seed are the zygote's
(neither the package nor the chapters draw random numbers; Python's own ``random`` reseeds
itself in a forked child); the :data:`UNUSED` modules are
absent (nothing a page computes uses them).

The two builds of ``make test`` compare every page's text (``tools/glued_values.py``), and
``tests/test_kernel_zygote.py`` checks that a notebook gives the same outputs in a forked and in an
ordinary kernel.  ``SLIDERCRANK_FORK_KERNELS=0`` turns the zygote off.

Protocol: the zygote listens on a Unix socket; each request is one connection carrying one JSON
line (``spawn``: argv, env, cwd -> pid; ``poll``: pid -> exit status and CPU seconds once the
kernel has exited, ``null`` before).  Only the zygote can reap its children, so the client's
``poll`` asks it.
"""
from __future__ import annotations

import json
import os
import resource
import runpy
import signal
import socket
import subprocess
import sys
import time
import traceback
from pathlib import Path

#: modules imported once in the zygote (anything missing is skipped: a smaller venv still works);
#: not ipykernel (its options read the kernel's environment when the module is imported: 0.03 s)
#: nor matplotlib_inline's backend (importing it registers the figure formatter with the running
#: IPython shell, which only the kernel has)
PRELOAD = (
    "IPython", "zmq", "tornado", "jupyter_client.session",
    # a page's first glue imports nbformat's schema validation, which compiles its grammars (1.3 s)
    "myst_nb", "myst_nb.ext.glue", "nbformat",
    "numpy", "scipy.integrate", "scipy.optimize", "scipy.linalg", "scipy.special",
    "scipy.interpolate", "scipy.signal", "scipy.sparse", "scipy.sparse.linalg", "scipy.stats",
    "pandas", "matplotlib", "matplotlib.pyplot", "sympy", "numba", "exudyn",
)
#: derivations of the package (symbolic and generated code, no model numbers) built once in the
#: zygote, as ``module:function`` called without arguments
PREPARE = ("slidercrank.pendulum._derivations:prepare",)
#: the package's modules that only the documentation build uses
SKIP = ("slidercrank.presentation._sphinx",)
#: optional modules that a dependency imports only to offer a feature the build never uses, and
#: that cost more to import than the rest of the stack: jsonschema imports ``rfc3987_syntax`` for
#: its "iri" format checks and that module compiles 38 grammars at import (1.3-3.6 s of CPU in
#: every process that imports nbformat); nbformat, nbclient, jupyter-cache and myst-nb validate
#: notebooks without format checks, and jsonschema imports it under ``suppress(ImportError)``
UNUSED = ("rfc3987_syntax",)
ENV_SWITCH = "SLIDERCRANK_FORK_KERNELS"
_INLINE = "module://matplotlib_inline.backend_inline"


def skip_unused() -> None:
    """Mark the :data:`UNUSED` modules as absent in this process (before anything imports them);
    a book-build process only: its forked kernels then do not import them either."""
    for name in UNUSED:
        sys.modules.setdefault(name, None)


def enabled() -> bool:
    return os.environ.get(ENV_SWITCH, "1") != "0" and hasattr(os, "fork")


# ----------------------------------------------------------------------------------- zygote side

def _preload() -> list[str]:
    import importlib

    # the backend ipykernel would choose, so that matplotlib's rcParams read it as in a kernel
    os.environ.setdefault("MPLBACKEND", _INLINE)
    skip_unused()
    failed = []
    # first, as the kernel configuration's exec_lines run it before any chapter import: the
    # warning filters that modules add when imported then stand in front of its "error" filter,
    # in the same order as in an ordinary kernel
    importlib.import_module("slidercrank._kernel")
    for name in PRELOAD:
        try:
            importlib.import_module(name)
        except Exception:
            failed.append(name)
    from slidercrank._modules import import_all

    import_all(skip=SKIP)
    for target in PREPARE:
        module, func = target.split(":")
        getattr(importlib.import_module(module), func)()
    # the zygote's own environment is not the kernels': each child gets the one it is given
    if os.environ.get("MPLBACKEND") == _INLINE:
        del os.environ["MPLBACKEND"]
    return failed


def exit_with(func, *args) -> None:
    """End a forked child with the outcome of ``func(*args)``: status 0, a SystemExit's code, or
    1 after printing the exception (never returns: ``os._exit`` runs no parent's clean-up)."""
    code = 1
    try:
        func(*args)
        code = 0
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
    except BaseException:
        traceback.print_exc()
    finally:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except Exception:
                pass
        os._exit(code)


def _become_kernel(req: dict) -> None:
    os.setsid()
    null = os.open(os.devnull, os.O_RDWR)
    os.dup2(null, 0)
    os.dup2(2, 1)                # the zygote's stdout is its control pipe
    os.chdir(req["cwd"])
    os.environ.clear()
    os.environ.update(req["env"])
    os.environ["JPY_PARENT_PID"] = str(os.getppid())   # exit with the zygote, as with a launcher
    sys.argv = [req["argv"][2], *req["argv"][3:]]
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    runpy.run_module("ipykernel_launcher", run_name="__main__", alter_sys=True)


def serve(sock_path: str) -> None:
    t0 = time.perf_counter()
    failed = _preload()
    import threading
    late = [m for m in ("ipykernel.kernelapp", "matplotlib_inline.backend_inline") if m in sys.modules]
    if late:
        raise RuntimeError(f"kernel_zygote: {late} must be imported by the kernel itself")
    if threading.active_count() != 1:
        raise RuntimeError("kernel_zygote: a preloaded module started a thread; forking is unsafe")
    srv = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    srv.bind(sock_path)
    srv.listen(16)
    ru = resource.getrusage(resource.RUSAGE_SELF)
    sys.stdout.write(json.dumps({"ready": True, "cpu_s": ru.ru_utime + ru.ru_stime,
                                 "wall_s": time.perf_counter() - t0, "failed": failed}) + "\n")
    sys.stdout.flush()
    done: dict[int, tuple[int, float]] = {}
    children: set[int] = set()

    def reap() -> None:
        for pid in list(children):
            got, status, usage = os.wait4(pid, os.WNOHANG)
            if got:
                children.discard(pid)
                done[pid] = (os.waitstatus_to_exitcode(status), usage.ru_utime + usage.ru_stime)

    srv.settimeout(1.0)
    while True:
        try:
            conn, _ = srv.accept()
        except socket.timeout:
            reap()
            if os.getppid() == 1:        # the build is gone
                break
            continue
        with conn:
            req = json.loads(conn.makefile("r").readline())
            if req["op"] == "spawn":
                pid = os.fork()
                if pid == 0:
                    srv.close()
                    conn.close()
                    exit_with(_become_kernel, req)
                children.add(pid)
                reply = {"pid": pid}
            elif req["op"] == "poll":
                reap()
                pid = req["pid"]
                reply = {"status": None if pid in children else done.get(pid, (0, 0.0))}
            elif req["op"] == "stop":
                reply = {"stopped": True}
                conn.sendall((json.dumps(reply) + "\n").encode())
                break
            else:
                reply = {"error": f"unknown op {req['op']!r}"}
            conn.sendall((json.dumps(reply) + "\n").encode())
    for pid in list(children):
        try:
            os.killpg(pid, signal.SIGKILL)
        except OSError:
            pass
        os.waitpid(pid, 0)


# ----------------------------------------------------------------------------------- client side

def _request(sock_path: str, req: dict) -> dict:
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
        s.connect(sock_path)
        s.sendall((json.dumps(req) + "\n").encode())
        return json.loads(s.makefile("r").readline())


class Zygote:
    """The zygote process, started by the build (``start``) and reached by any process through
    its socket path."""

    def __init__(self):
        import tempfile

        # a short path of its own (a Unix socket path has at most 107 bytes)
        self.folder = tempfile.mkdtemp(prefix="slidercrank-zygote-")
        self.sock = os.path.join(self.folder, "socket")
        self.proc: subprocess.Popen | None = None
        self.info: dict = {}

    def start(self) -> None:
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), self.sock],
                                     stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, text=True)

    def wait_ready(self) -> dict:
        if self.info:
            return self.info
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"kernel zygote exited with {self.proc.wait()} before it was ready")
        self.info = json.loads(line)
        return self.info

    def stop(self) -> None:
        if self.proc is None:
            return
        try:
            _request(self.sock, {"op": "stop"})
        except OSError:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        if os.path.exists(self.sock):
            os.unlink(self.sock)
        os.rmdir(self.folder)


def wait_for(sock_path: str, timeout: float = 300.0) -> None:
    """Block until the zygote at ``sock_path`` answers (it binds its socket once it has imported
    everything)."""
    end = time.monotonic() + timeout
    while True:
        try:
            _request(sock_path, {"op": "poll", "pid": -1})
            return
        except (FileNotFoundError, ConnectionRefusedError):
            if time.monotonic() > end:
                raise RuntimeError(f"kernel zygote at {sock_path} did not start within {timeout:.0f} s")
            time.sleep(0.05)


class ForkedProcess:
    """The part of ``subprocess.Popen`` that jupyter_client's local provisioner uses, for a
    kernel forked by the zygote."""

    stdin = stdout = stderr = None

    def __init__(self, sock_path: str, pid: int):
        self.sock, self.pid = sock_path, pid
        self.returncode: int | None = None
        self.cpu_s: float | None = None

    def poll(self) -> int | None:
        if self.returncode is None:
            status = _request(self.sock, {"op": "poll", "pid": self.pid})["status"]
            if status is not None:
                self.returncode, self.cpu_s = status
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        end = None if timeout is None else time.monotonic() + timeout
        while self.poll() is None:
            if end is not None and time.monotonic() > end:
                raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout)
            time.sleep(0.02)
        return self.returncode

    def send_signal(self, sig: int) -> None:
        if self.poll() is None:
            os.kill(self.pid, sig)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)


def _forkable(cmd: list[str]) -> bool:
    return (len(cmd) >= 3 and os.path.realpath(cmd[0]) == os.path.realpath(sys.executable)
            and cmd[1] == "-m" and cmd[2] == "ipykernel_launcher")


def kernel_manager_class(sock_path: str, launched: list):
    """An ``AsyncKernelManager`` whose kernels the zygote at ``sock_path`` forks; each launched
    :class:`ForkedProcess` is appended to ``launched`` (its CPU time is known once it exits)."""
    from jupyter_client.manager import AsyncKernelManager
    from jupyter_client.provisioning.local_provisioner import LocalProvisioner

    class ForkProvisioner(LocalProvisioner):
        async def launch_kernel(self, cmd, **kwargs):
            if not _forkable(cmd):
                return await super().launch_kernel(cmd, **kwargs)
            env = dict(kwargs.get("env") or os.environ)
            cwd = str(kwargs.get("cwd") or os.getcwd())
            pid = _request(sock_path, {"op": "spawn", "argv": list(cmd), "env": env, "cwd": cwd})["pid"]
            self.process = ForkedProcess(sock_path, pid)
            launched.append(self.process)
            self.pid = self.pgid = pid            # the child is the leader of its own session
            self.cwd = cwd
            return self.connection_info

    class ForkKernelManager(AsyncKernelManager):
        async def _async_pre_start_kernel(self, **kw):
            import uuid

            if self.provisioner is None:
                self.kernel_id = self.kernel_id or kw.pop("kernel_id", str(uuid.uuid4()))
                self.provisioner = ForkProvisioner(kernel_id=self.kernel_id,
                                                   kernel_spec=self.kernel_spec, parent=self)
            return await super()._async_pre_start_kernel(**kw)

    return ForkKernelManager


if __name__ == "__main__":
    serve(sys.argv[1])
