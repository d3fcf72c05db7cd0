#!/usr/bin/env python3
"""PyTorch parity test (ctest torch_parity): the PyTorch module built by speedpilot_torch.py
from a shipped model file gives the same outputs as the C++ network on the same frames.

For each MODEL: tests/nets/torch_parity_dump (C++) renders frames and writes them with its
preprocessed first frame, its per-frame outputs (streamed one frame at a time, the LSTM state
carried) and states; this script loads MODEL into PyTorch, does the same and compares:
  preprocessing   max |x_py - x_cpp|            <= 1e-5
  output (SI)     max |y_py - y_cpp| eval mode  <= --tol (1e-4)
  linear output   train mode, no output ReLU    <= --tol
  LSTM h, c       after every frame             <= --tol
  batch == stream the whole sequence at once vs frame by frame <= --tol
and exports ONNX (checked with onnx.checker where python3-onnx is installed).
Exit 77 (ctest: skipped) when PyTorch is missing.
"""
import argparse
import os
import subprocess
import sys
import tempfile

try:
    import torch
except ImportError:
    print("SKIP: PyTorch is not installed for %s (Debian: apt-get install python3-torch)" % sys.executable)
    sys.exit(77)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import speedpilot_torch as sp  # noqa: E402


def maxdiff(a, b):
    if a.shape != b.shape:
        raise AssertionError("shape %s vs %s" % (tuple(a.shape), tuple(b.shape)))
    return float((a.double() - b.double()).abs().max()) if a.numel() else 0.0


def check(model, dump, frames, tol, workdir):
    out = os.path.join(workdir, os.path.basename(model) + ".cpp.pt")
    subprocess.run([dump, model, out, str(frames)], check=True)
    ref = dict(torch.jit.load(out).named_buffers())
    module, card = sp.load_model(model)
    scale = float(card["label_scale"])
    failures, rows = [], []

    def expect(name, d, bound):
        rows.append("  %-22s max |diff| %.3g (bound %.0e)" % (name, d, bound))
        if not d <= bound:
            failures.append(name)

    xs = torch.stack([sp.preprocess(f, card) for f in ref["frames"]])
    expect("preprocessing", maxdiff(xs[0], ref["input0"]), 1e-5)
    if sp.input_channels(card["net"]) == 6:
        xs = sp.with_motion(xs, None, card)  # each frame and its difference from the one before
    with torch.no_grad():
        for mode in ("eval", "train"):
            module.train(mode == "train")
            h = c = None
            ys, hs, cs = [], [], []
            for k in range(xs.shape[0]):
                y, h, c = module(xs[k][None, None], h, c)
                ys.append(y.reshape(()))
                if module.recurrent:
                    hs.append(h.reshape(-1))
                    cs.append(c.reshape(-1))
            ys = torch.stack(ys)
            if mode == "eval":
                expect("output (SI units)", maxdiff(ys * scale, ref["output"]), tol)
                if module.recurrent:
                    expect("LSTM h per frame", maxdiff(torch.stack(hs), ref["h"]), tol)
                    expect("LSTM c per frame", maxdiff(torch.stack(cs), ref["c"]), tol)
                yb, _, _ = module(xs[None])
                expect("batch == stream", maxdiff(yb.reshape(-1), ys), tol)
            else:
                expect("linear (train mode)", maxdiff(ys, ref["linear"]), tol)
                spread = float(ref["linear"].max() - ref["linear"].min())
                rows.append("  linear output spread %.4g over %d frames" % (spread, xs.shape[0]))
                if not spread > 1e-4:
                    failures.append("outputs do not vary with the frames (a trivial comparison)")
    module.eval()
    onnx_path = os.path.join(workdir, os.path.basename(model) + ".onnx")
    sp.export_onnx(model, onnx_path)
    try:
        import onnx
    except ImportError:
        rows.append("  onnx export %d bytes (onnx package absent: not checked)" % os.path.getsize(onnx_path))
    else:
        onnx.checker.check_model(onnx.load(onnx_path))
        rows.append("  onnx export %d bytes, onnx.checker ok" % os.path.getsize(onnx_path))
    print("%s (%s):" % (model, card["arch"]))
    print("\n".join(rows))
    return failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dump", required=True, help="the torch_parity_dump executable")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("models", nargs="+")
    a = ap.parse_args()
    torch.manual_seed(0)
    torch.set_num_threads(1)
    bad = []
    with tempfile.TemporaryDirectory(prefix="sp_parity_") as tmp:
        for m in a.models:
            bad += ["%s: %s" % (m, f) for f in check(m, a.dump, a.frames, a.tol, tmp)]
    if bad:
        print("FAILED:\n  " + "\n  ".join(bad))
        return 1
    print("parity ok: %d model(s), torch %s" % (len(a.models), torch.__version__))
    return 0


if __name__ == "__main__":
    sys.exit(main())
