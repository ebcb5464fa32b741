"""Ctrl-C during build_map: the build stops at the next batch boundary, writes its final
checkpoint, raises KeyboardInterrupt, and the checkpoint can be resumed to the full budget."""

import os
import signal
import subprocess
import sys
import textwrap

import pytest

import safeite


def test_sigint_from_the_progress_callback(small_map_config, tmp_path):
    out = tmp_path / "m.h5"
    calls = []

    def progress(p):
        calls.append(p["evaluations"])
        if len(calls) == 2:
            # To this thread, so that the handler has run before the next batch boundary (a
            # process-directed os.kill may be delivered to a worker thread, a little later).
            signal.raise_signal(signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        safeite.build_map(str(small_map_config), str(out), progress=progress, checkpoint_every=1000)
    assert calls == [100, 150]  # stopped at the batch boundary after the signal
    m = safeite.Map.load(str(out))
    assert m.metadata["evaluations"] == 150
    summary = safeite.build_map(str(small_map_config), str(out), resume=True)
    assert summary["evaluations"] == 300 and not summary["interrupted"]


def test_exception_in_progress_keeps_the_checkpoint(small_map_config, tmp_path):
    out = tmp_path / "m.h5"

    def progress(p):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        safeite.build_map(str(small_map_config), str(out), progress=progress)
    assert safeite.Map.load(str(out)).metadata["evaluations"] == 100


def test_sigint_from_another_process(small_map_config, tmp_path):
    out = tmp_path / "m.h5"
    script = textwrap.dedent(f"""
        import sys, safeite
        def progress(p):
            print(p["evaluations"], flush=True)
        try:
            safeite.build_map({str(small_map_config)!r}, {str(out)!r}, progress=progress, evals=100000)
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(3)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=os.environ)
    first = child.stdout.readline()
    assert first.strip() == "100"
    child.send_signal(signal.SIGINT)
    rest = child.stdout.read()
    assert child.wait(timeout=120) == 3
    assert rest.strip().endswith("interrupted")
    done = int(rest.split()[-2]) if len(rest.split()) > 1 else 100
    assert safeite.Map.load(str(out)).metadata["evaluations"] == done
