#!/usr/bin/env python3
"""Export a speedpilot model (MODEL.pt + MODEL.json) to ONNX, and optionally to a PyTorch
state dict / TorchScript file. See docs/nets.md, "PyTorch and ONNX".

  python3 scripts/torch_export/export_onnx.py assets/models/speednet --onnx speednet.onnx
  python3 scripts/torch_export/export_onnx.py assets/models/lateralnet --onnx lat.onnx --state-dict lat.pth

The ONNX graph takes normalized frames [B,T,3,crop_h,crop_w] (preprocess() of the card's input
spec: centre crop, RGB, /255, (x - mean) / std), and for lstm / lstm_lp the state h0, c0
[1,B,hidden]; it returns the output in SI units (m/s or 1/m) [B,T] (+ h1, c1). Where the onnx
package is installed (Debian: python3-onnx), the file is checked with onnx.checker.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

try:
    import torch
except ImportError:
    sys.exit("export_onnx: needs PyTorch (Debian: apt-get install python3-torch)")

import speedpilot_torch as sp  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("model", help="MODEL stem, MODEL.pt or MODEL.json")
    ap.add_argument("--onnx", help="write the ONNX graph here")
    ap.add_argument("--state-dict", help="write the PyTorch state dict (torch.save) here")
    ap.add_argument("--opset", type=int, default=13)
    a = ap.parse_args()
    module, card = sp.load_model(a.model)
    print("%s: %s, %d parameters, output %s (x %g)" % (sp.model_stem(a.model), card["arch"],
                                                       card["parameter_count"], card["output"], card["label_scale"]))
    if a.state_dict:
        torch.save(module.state_dict(), a.state_dict)
        print("state dict ->", a.state_dict)
    if a.onnx:
        names_in, names_out = sp.export_onnx(a.model, a.onnx, a.opset)
        print("onnx -> %s (inputs %s, outputs %s)" % (a.onnx, ", ".join(names_in), ", ".join(names_out)))
        try:
            import onnx
        except ImportError:
            print("onnx package not installed: graph not checked (Debian: python3-onnx)")
        else:
            onnx.checker.check_model(onnx.load(a.onnx))
            print("onnx.checker: ok")


if __name__ == "__main__":
    main()
