"""speedpilot model files in PyTorch: the card-driven equivalents of the C++ SpeedNet and
LateralNet (nets/speed_net.cpp, nets/lateral_net.cpp), the loader of MODEL.pt + MODEL.json, and
the input preprocessing (nets/preprocess.cpp). Needs only torch (Debian: python3-torch).

    import speedpilot_torch as sp
    model, card = sp.load_model("assets/models/speednet")   # eval() mode
    x = sp.preprocess(frame_bgr_uint8, card)                 # [3, crop_h, crop_w]
    y, h, c = model(x[None, None])                           # y [1, 1] in label units
    # a motion-input card (net.motion_input): x = sp.with_motion(frames [n,3,H,W], before, card)[k]
    speed_mps = y * card["label_scale"]

MODEL.pt is what LibTorch's torch::save(module) writes: a TorchScript archive whose attributes
are the parameters under the C++ module's names (trunk.conv0.weight, fc1.bias, lstm.weight_ih_l0,
head.0.weight, ...). The PyTorch modules below use the same names, so the state dict loads
strictly: a missing, extra or mis-shaped tensor is an error, as in the C++ loader.
"""
import json
import os

import torch
import torch.nn as nn
import torch.nn.functional as F

CARD_FORMAT = "speedpilot-model"
CARD_VERSION = 1


def _fnv1a64(data: bytes) -> str:
    h = 14695981039346656037  # FNV-1a 64 offset basis (common/fnv1a.h)
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return "fnv1a64:%016x" % h


def input_channels(net):
    """6 for a motion-input SpeedNet (each frame and its difference from the frame before), else 3."""
    return 6 if net.get("motion_input", False) else 3


def with_motion(frames, before, card):
    """Consecutive frames' inputs [n,3,h,w] (+ the frame before them, or None) -> [n,6,h,w],
    exactly nets/preprocess.cpp with_motion(): cat(x_t, (x_t - x_{t-1}) / motion_std); no frame
    before: zero difference."""
    first = frames[:1] if before is None else before[None]
    prev = torch.cat([first, frames[:-1]])
    scale = torch.tensor(card["input"].get("motion_std", [1.0, 1.0, 1.0]), dtype=torch.float32).view(1, 3, 1, 1)
    return torch.cat([frames, (frames - prev) / scale], 1)


class ConvStack(nn.Module):
    """Conv2d + ReLU chain, no padding; children conv0, conv1, ... as in the C++ ConvStack."""

    def __init__(self, convs, input_h, input_w, in_channels=3):
        super().__init__()
        c, h, w = in_channels, input_h, input_w
        self.n = len(convs)
        for i, s in enumerate(convs):
            k, st = s["kernel"], s["stride"]
            self.add_module("conv%d" % i, nn.Conv2d(c, s["out_channels"], k, stride=st))
            c, h, w = s["out_channels"], (h - k) // st + 1, (w - k) // st + 1
            if h < 1 or w < 1:
                raise ValueError("conv%d shrinks the map below 1x1" % i)
        self.flat_size = c * h * w

    def forward(self, x):
        for i in range(self.n):
            x = F.relu(getattr(self, "conv%d" % i)(x))
        return x


class SpeedNet(nn.Module):
    """frames [B,T,3,H,W] (+ LSTM state) -> speed [B,T] in label units, state'.

    vanilla: FC in place of the LSTM, no state (h, c are returned as given). The output ReLU
    applies in eval() mode only, as in C++. A card with net.ego_head holds the ego-speed head
    (a linear output of the LSTM state, trained on the speed now): its weights load, strictly as
    the rest, and forward() stays the target speed alone, the one output the car uses."""

    def __init__(self, card):
        super().__init__()
        net = card["net"]
        self.recurrent = card["arch"] in ("lstm", "lstm_lp")
        self.trunk = ConvStack(net["convs"], net["input_h"], net["input_w"], input_channels(net))
        fc, t = net["fc"], net["temporal"]
        self.fc1 = nn.Linear(self.trunk.flat_size, fc[0])
        self.fc2 = nn.Linear(fc[0], fc[1])
        if self.recurrent:
            self.lstm = nn.LSTM(fc[1], t, batch_first=True)
        else:
            self.fc_temporal = nn.Linear(fc[1], t)
        self.out = nn.Linear(t, 1)
        if net.get("ego_head", False):
            self.ego = nn.Linear(t, 1)
        self.hidden = t

    def features(self, x):
        f = self.trunk(x).flatten(1)
        return F.relu(self.fc2(F.relu(self.fc1(f))))

    def forward(self, x, h0=None, c0=None):
        b, t = x.shape[0], x.shape[1]
        f = self.features(x.flatten(0, 1)).reshape(b, t, -1)
        h, c = h0, c0
        if self.recurrent:
            if h0 is None:
                y, (h, c) = self.lstm(f)
            else:
                y, (h, c) = self.lstm(f, (h0, c0))
            f = y.reshape(b * t, -1)
        else:
            f = F.relu(self.fc_temporal(f.reshape(b * t, -1)))
        y = self.out(f).reshape(b, t)
        if not self.training:
            y = F.relu(y)
        return y, h, c


class LateralNet(nn.Module):
    """frames [B,T,3,H,W] -> curvature [B,T] in label units (no state, no output ReLU)."""

    def __init__(self, card):
        super().__init__()
        net = card["net"]
        self.recurrent = False
        self.trunk = ConvStack(net["convs"], net["input_h"], net["input_w"], input_channels(net))
        layers, width = [], self.trunk.flat_size
        for hidden in net["fc"]:
            layers += [nn.Linear(width, hidden), nn.ReLU()]
            width = hidden
        layers.append(nn.Linear(width, 1))
        self.head = nn.Sequential(*layers)

    def forward(self, x, h0=None, c0=None):
        b, t = x.shape[0], x.shape[1]
        y = self.head(self.trunk(x.flatten(0, 1)).flatten(1)).reshape(b, t)
        return y, h0, c0


def read_card(path):
    with open(path, "r", encoding="utf-8") as f:
        card = json.load(f)
    if card.get("format") != CARD_FORMAT or card.get("version") != CARD_VERSION:
        raise ValueError("%s: not a speedpilot model card (format/version)" % path)
    return card


def model_stem(path):
    for ext in (".pt", ".json"):
        if path.endswith(ext) and len(path) > len(ext):
            return path[: -len(ext)]
    return path


def build(card):
    return LateralNet(card) if card["arch"] == "lateral" else SpeedNet(card)


def load_model(model):
    """MODEL (stem, .pt or .json) -> (module in eval mode, card dict)."""
    stem = model_stem(model)
    card = read_card(stem + ".json")
    with open(stem + ".pt", "rb") as f:
        weights = f.read()
    digest = card.get("weights_digest")
    if digest and digest != _fnv1a64(weights):
        raise ValueError("%s.json: weights_digest does not match %s.pt (card/weights mismatch)" % (stem, stem))
    archive = torch.jit.load(stem + ".pt", map_location="cpu")
    state = {k: v.detach().clone() for k, v in archive.named_parameters()}
    state.update({k: v.detach().clone() for k, v in archive.named_buffers()})
    module = build(card)
    module.load_state_dict(state, strict=True)
    count = sum(p.numel() for p in module.parameters())
    if count != card["parameter_count"]:
        raise ValueError("%s.json: parameter_count %d differs from the weights' %d" % (stem, card["parameter_count"], count))
    module.eval()
    return module, card


def centre_crop_x(card):
    return (card["input"]["frame_w"] - card["input"]["crop_w"]) // 2


def preprocess(frame_bgr, card, crop_x=None):
    """uint8 [frame_h, frame_w, 3] BGR (OpenCV order) -> float32 [3, crop_h, crop_w], exactly
    nets/preprocess.cpp: sub-crop at (crop_x, 0), RGB, /255, (x - mean) / std."""
    inp = card["input"]
    if frame_bgr.dtype != torch.uint8 or tuple(frame_bgr.shape) != (inp["frame_h"], inp["frame_w"], 3):
        raise ValueError("expected a %dx%d uint8 BGR frame, got %s %s" % (inp["frame_w"], inp["frame_h"],
                                                                          frame_bgr.dtype, tuple(frame_bgr.shape)))
    x0 = centre_crop_x(card) if crop_x is None else crop_x
    crop = frame_bgr[: inp["crop_h"], x0: x0 + inp["crop_w"]].flip(-1)  # BGR -> RGB
    mean = torch.tensor(inp["mean"], dtype=torch.float32).view(3, 1, 1)
    std = torch.tensor(inp["std"], dtype=torch.float32).view(3, 1, 1)
    return ((crop.permute(2, 0, 1).to(torch.float32) / 255.0) - mean) / std


class OnnxWrapper(nn.Module):
    """The exported graph: normalized frames [B,T,C,H,W] (C = input_channels: a motion input's
    caller composes with_motion) (+ h0, c0 [1,B,hidden] for the LSTM
    nets) -> output [B,T] in SI units (label_scale applied) (+ h1, c1)."""

    def __init__(self, module, card):
        super().__init__()
        self.module = module
        self.scale = float(card["label_scale"])

    def forward(self, frames, h0=None, c0=None):
        y, h, c = self.module(frames, h0, c0)
        if h0 is None:
            return y * self.scale
        return y * self.scale, h, c


def export_onnx(model, out_path, opset=13):
    """Writes MODEL as ONNX; returns the input and output names."""
    module, card = load_model(model)
    wrapper = OnnxWrapper(module, card).eval()
    inp = card["input"]
    frames = torch.zeros(1, 2, input_channels(card["net"]), inp["crop_h"], inp["crop_w"])
    if module.recurrent:
        h0 = torch.zeros(1, 1, module.hidden)
        args, names_in, names_out = (frames, h0, h0.clone()), ["frames", "h0", "c0"], ["output", "h1", "c1"]
        axes = {"frames": {0: "batch", 1: "time"}, "h0": {1: "batch"}, "c0": {1: "batch"},
                "output": {0: "batch", 1: "time"}, "h1": {1: "batch"}, "c1": {1: "batch"}}
    else:
        args, names_in, names_out = (frames,), ["frames"], ["output"]
        axes = {"frames": {0: "batch", 1: "time"}, "output": {0: "batch", 1: "time"}}
    os.makedirs(os.path.dirname(os.path.abspath(out_path)), exist_ok=True)
    with torch.no_grad():
        torch.onnx.export(wrapper, args, out_path, input_names=names_in, output_names=names_out,
                          dynamic_axes=axes, opset_version=opset)
    return names_in, names_out
