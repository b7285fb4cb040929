#!/usr/bin/python3
"""PyTorch interop for the project's network files (format cassie_irl_mlp_v1).

The format (include/cassie_irl/control/policy_network.h, read by src/control/policy_network.cpp):
a YAML map with `format: cassie_irl_mlp_v1`, optional `input_mean` / `input_std` (one entry per
input), and `layers:` applied in order, each `weights` (out x in, one list per output row), `bias`
(out) and `activation` (tanh | relu | linear), evaluated in double precision:
    y = act_k(W_k ... act_1(W_1 ((x - mean) / std) + b_1) ... + b_k).
Every other top-level key is metadata and is kept by every conversion below: a policy file
(config/policies/expert_mlp.yaml, train_sac's policy_mlp.yaml) carries `action_scale` (rad per
unit of output; loadImitationPolicyFile needs it), `observation`, `trained_by`, ...; a reward file
(config/rewards/reward_mlp.yaml, rl/reward_model.h) carries `kind: reward`,
`input: state_action | state`, `obs_dim`, `act_dim`, `version`.

  scripts/torch_interop.py export FILE.yaml OUT.pt [--float64]
      OUT.pt is a TorchScript module: `torch.jit.load("OUT.pt")(x)` (x of shape N x in, or one
      input of shape in) gives the network's output, float32 unless --float64 (an input of
      another dtype is converted). The module (class CassieMlp below) holds the normalisation as
      buffers `input_mean`, `input_std` (zeros / ones when the file has none) and the layers as
      `layers`, an nn.Sequential of Linear / Tanh / ReLU. The metadata travels twice:
        - as attributes: `meta_yaml` (str: every top-level key other than layers / input_mean /
          input_std, as YAML), `input_size`, `output_size` (int), and each scalar metadata key
          whose name is a free identifier (action_scale: float, kind: str, obs_dim: int, ...).
          Python: `m.action_scale`; C++: `m.attr("action_scale").toDouble()`.
        - as the extra file `meta.yaml` (the same text as meta_yaml). Python:
          `files = {"meta.yaml": ""}; torch.jit.load("OUT.pt", _extra_files=files)`;
          C++: `torch::jit::ExtraFilesMap f{{"meta.yaml", ""}}; torch::jit::load(p, c10::nullopt, f);`
  scripts/torch_interop.py export-state-dict FILE.yaml OUT.pt [--float64]
      OUT.pt is a plain state_dict (str -> tensor, keys 0.weight, 0.bias, 2.weight, ...) of an
      nn.Sequential of Linear / Tanh / ReLU, as written by build_sequential(): a Linear per
      layer, followed by Tanh or ReLU unless the layer is linear. A normalisation in the file is
      folded into the first Linear (W' = W / std column-wise, b' = b - W' mean, computed in
      float64). A state_dict does not record its activations, so they and the metadata are kept
      in the state_dict's own `_metadata` (which torch.save keeps and load_state_dict ignores)
      under the key "cassie_irl", as strings only (so torch.load(..., weights_only=True)
      reads it): {"format": "cassie_irl_mlp_v1", "activations": "relu,relu,tanh",
      "meta_yaml": "<the metadata as YAML>", "folded_normalisation": "true" | "false"}.
      load_policy(path) below rebuilds the module:
          import sys; sys.path.insert(0, "scripts"); from torch_interop import load_policy
          policy = load_policy("expert_sd.pt")    # nn.Sequential, eval mode
  scripts/torch_interop.py import MODEL.pt OUT.yaml [--activations tanh,tanh,linear]
          [--action-scale S] [--kind policy|reward] [--input state_action|state]
          [--obs-dim N] [--act-dim N] [--meta KEY=VALUE ...]
          [--input-mean FILE --input-std FILE]
      MODEL.pt is one of: a state_dict of an nn.Sequential MLP (keys 0.weight, 0.bias,
      2.weight, ...; a common prefix such as "net." is allowed; a {"state_dict": ...} checkpoint
      wrapper is unwrapped; keys input_mean / input_std are taken as the normalisation), a
      pickled nn.Sequential, or a TorchScript module (an nn.Sequential, or a CassieMlp written
      by `export`). --activations gives one activation per Linear layer; it may be left out when
      the model itself says (a module's Tanh / ReLU children, or the "cassie_irl" entry that
      export-state-dict writes), and must agree with it when given. Numbers are written with
      repr (the exact double value of each float32), so the C++ loader reproduces the torch
      weights bit for bit. --input-mean / --input-std read a normalisation (.npy, .pt tensor, or
      text: numbers separated by commas, spaces or newlines, or a YAML list). Metadata found in
      the model is kept; the flags override it. --kind reward needs input, obs_dim and act_dim
      (flags or the model's metadata) and a network of obs_dim (+ act_dim) inputs and 1 output.
      Anything that is not a chain of Linear layers with matching shapes is refused with a
      message naming the offending key (or child module).
  scripts/torch_interop.py check FILE.yaml MODEL.pt [--samples 100] [--seed 0] [--tolerance 1e-5]
      evaluates FILE.yaml in numpy float64 and MODEL.pt (anything load_policy reads) in torch on
      random inputs (mean + std * U(-1, 1) per input, rounded to the model's dtype and fed to
      both), prints the worst absolute difference; exit status 1 when it exceeds --tolerance
      (default 1e-5). Float32 is the limit here, not the conversion: the shipped networks' hidden
      pre-activations reach ~100 on such inputs, where a float32 ulp is ~1e-5, so a float32 module
      differs from the float64 YAML by a few 1e-6 (up to ~2e-5 on N(0, 1) inputs, whose hidden
      values are larger); a --float64 export differs by ~1e-15.
  scripts/torch_interop.py write-probe FILE.yaml PROBE.csv [--samples 50] [--seed 0] [--no-header]
      writes random inputs (as for check, in float64) and FILE.yaml's outputs computed in numpy float64, one
      row per sample: the inputs, then the outputs (repr, full double precision), after a header
      row in_0,...,in_{n-1},out_0,...,out_{m-1} unless --no-header.

Exit status: 0 done, 1 check failed, 2 bad arguments or a file that cannot be converted.
Needs python3-torch (Debian's 1.13), python3-yaml and python3-numpy.
"""
import argparse
import collections
import io
import math
import os
import re
import sys
import zipfile

import numpy as np
import yaml

try:
    import torch
    from torch import nn
except ImportError:  # the message is given by main(); module-level users get the ImportError
    torch = None
    nn = None

FORMAT = "cassie_irl_mlp_v1"
ACTIVATIONS = ("tanh", "relu", "linear")
TOLERANCE = 1e-5
STRUCTURE_KEYS = ("format", "input_mean", "input_std", "layers")
SD_META_KEY = "cassie_irl"


class InteropError(Exception):
    """A file that cannot be read or converted; the message says why."""


# ------------------------------------------------------------------------------------ YAML side

_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_BaseLoader):
    """Safe loader that also reads YAML 1.2 floats such as 1e-05 (YAML 1.1 needs a dot), as
    yaml-cpp does."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."))


class MlpSpec:
    """One cassie_irl_mlp_v1 network in float64: layers [(W out x in, b out, activation)],
    input_mean / input_std (arrays or None) and the metadata (an ordered dict)."""

    def __init__(self, layers, input_mean=None, input_std=None, meta=None):
        self.layers = layers
        self.input_mean = input_mean
        self.input_std = input_std
        self.meta = collections.OrderedDict(meta or {})
        self.validate()

    @property
    def input_size(self):
        return self.layers[0][0].shape[1]

    @property
    def output_size(self):
        return self.layers[-1][0].shape[0]

    @property
    def activations(self):
        return [a for _, _, a in self.layers]

    def mean_or_zero(self):
        return self.input_mean if self.input_mean is not None else np.zeros(self.input_size)

    def std_or_one(self):
        return self.input_std if self.input_std is not None else np.ones(self.input_size)

    def validate(self, where="network"):
        if not self.layers:
            raise InteropError(f"{where}: an MLP needs at least one layer")
        for i, (w, b, act) in enumerate(self.layers):
            if w.ndim != 2 or b.ndim != 1 or b.shape[0] != w.shape[0]:
                raise InteropError(f"{where}: layers[{i}]: bias has {b.shape} entries, weights "
                                   f"are {w.shape}")
            if i > 0 and w.shape[1] != self.layers[i - 1][0].shape[0]:
                raise InteropError(f"{where}: layers[{i}] takes {w.shape[1]} inputs but "
                                   f"layers[{i - 1}] gives {self.layers[i - 1][0].shape[0]}")
            if not (np.isfinite(w).all() and np.isfinite(b).all()):
                raise InteropError(f"{where}: layers[{i}] holds a non-finite value")
            if act not in ACTIVATIONS:
                raise InteropError(f"{where}: layers[{i}].activation '{act}' is unknown "
                                   f"(tanh | relu | linear)")
        n = self.input_size
        for name, v in (("input_mean", self.input_mean), ("input_std", self.input_std)):
            if v is None:
                continue
            if v.ndim != 1 or v.shape[0] != n:
                raise InteropError(f"{where}: {name} has {v.size} entries, the network takes {n}")
            if not np.isfinite(v).all():
                raise InteropError(f"{where}: {name} holds a non-finite value")
        if self.input_std is not None and not (self.input_std > 0).all():
            raise InteropError(f"{where}: input_std must be > 0")

    def evaluate(self, x):
        """numpy float64 evaluation, as MlpNetwork::evaluate does; x: N x in (or in)."""
        y = (np.asarray(x, dtype=np.float64) - self.mean_or_zero()) / self.std_or_one()
        for w, b, act in self.layers:
            y = y @ w.T + b
            if act == "tanh":
                y = np.tanh(y)
            elif act == "relu":
                y = np.maximum(y, 0.0)
        return y


def _number_list(node, where):
    if not isinstance(node, list):
        raise InteropError(f"{where} must be a list")
    out = np.empty(len(node), dtype=np.float64)
    for i, v in enumerate(node):
        if isinstance(v, bool):
            raise InteropError(f"{where}[{i}] is not a number")
        try:
            out[i] = float(v)
        except (TypeError, ValueError):
            raise InteropError(f"{where}[{i}] is not a number") from None
    return out


def read_yaml(path):
    """Reads a cassie_irl_mlp_v1 file into an MlpSpec (the checks of policy_network.cpp)."""
    if not os.path.exists(path):
        raise InteropError(f"network file '{path}' does not exist")
    try:
        with open(path) as f:
            root = yaml.load(f, Loader=_Loader)
    except yaml.YAMLError as e:
        raise InteropError(f"network file '{path}' is not valid YAML: {e}") from None
    if not isinstance(root, dict):
        raise InteropError(f"network file '{path}' is not a YAML map")
    fmt = root.get("format", "")
    if fmt != FORMAT:
        raise InteropError(f"network file '{path}': format '{fmt}' is not supported "
                           f"(expected format: {FORMAT})")
    layers_node = root.get("layers")
    if not isinstance(layers_node, list) or not layers_node:
        raise InteropError(f"network file '{path}': 'layers' must be a non-empty list")
    layers = []
    for i, ln in enumerate(layers_node):
        where = f"network file '{path}': layers[{i}]"
        if not isinstance(ln, dict):
            raise InteropError(f"{where} must be a map")
        rows = ln.get("weights")
        if not isinstance(rows, list) or not rows:
            raise InteropError(f"{where}.weights must be a list of rows")
        w = [_number_list(r, f"{where}.weights[{r_i}]") for r_i, r in enumerate(rows)]
        if len({len(r) for r in w}) != 1:
            raise InteropError(f"{where}.weights rows differ in length")
        b = _number_list(ln.get("bias"), f"{where}.bias")
        act = ln.get("activation", "linear")
        layers.append((np.stack(w), b, str(act)))
    mean = (_number_list(root["input_mean"], f"network file '{path}': input_mean")
            if "input_mean" in root else None)
    std = (_number_list(root["input_std"], f"network file '{path}': input_std")
           if "input_std" in root else None)
    meta = collections.OrderedDict((k, v) for k, v in root.items() if k not in STRUCTURE_KEYS[1:])
    spec = MlpSpec.__new__(MlpSpec)
    spec.layers, spec.input_mean, spec.input_std, spec.meta = layers, mean, std, meta
    spec.validate(f"network file '{path}'")
    return spec


def format_number(v):
    """repr of the double (round-trips exactly through yaml-cpp's strtod), with a dot before an
    exponent so that YAML 1.1 readers see a float too."""
    s = repr(float(v))
    if "e" in s:
        mant, exp = s.split("e")
        if "." not in mant:
            s = f"{mant}.0e{exp}"
    return s


def _number_row(values):
    return "[" + ", ".join(format_number(v) for v in values) + "]"


def _dump_meta(key, value):
    return yaml.safe_dump({key: value}, default_flow_style=False, sort_keys=False,
                          width=float("inf"), allow_unicode=True)


def write_yaml(spec, path, comment=None):
    """Writes spec as cassie_irl_mlp_v1 (format first, then the metadata in order, then the
    normalisation and the layers); written to PATH.tmp and renamed."""
    spec.validate()
    out = io.StringIO()
    if comment:
        for line in comment.splitlines():
            out.write(f"# {line}\n")
    out.write(f"format: {FORMAT}\n")
    for k, v in spec.meta.items():
        if k in STRUCTURE_KEYS:
            continue
        out.write(_dump_meta(k, v))
    if spec.input_mean is not None:
        out.write(f"input_mean: {_number_row(spec.input_mean)}\n")
    if spec.input_std is not None:
        out.write(f"input_std: {_number_row(spec.input_std)}\n")
    out.write("layers:\n")
    for w, b, act in spec.layers:
        out.write(f"  - activation: {act}\n")
        out.write(f"    bias: {_number_row(b)}\n")
        out.write("    weights:\n")
        for row in w:
            out.write(f"      - {_number_row(row)}\n")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(out.getvalue())
    os.replace(tmp, path)


def meta_text(spec):
    """The metadata as a YAML document (the `meta_yaml` attribute / meta.yaml extra file)."""
    return "".join(_dump_meta(k, v) for k, v in spec.meta.items()
                   if k not in STRUCTURE_KEYS[1:]) or "{}\n"


# ------------------------------------------------------------------------------------ torch side

def _require_torch():
    if torch is None:
        raise InteropError("PyTorch is not installed for /usr/bin/python3 "
                           "(Debian: apt-get install python3-torch)")


if nn is not None:
    class CassieMlp(nn.Module):
        """A cassie_irl_mlp_v1 network as a TorchScript-able module: normalisation buffers and
        an nn.Sequential of Linear / Tanh / ReLU; forward(x) for x of shape N x in (or in)."""

        def __init__(self, spec, dtype=torch.float32):
            super().__init__()
            self.register_buffer("input_mean", torch.tensor(spec.mean_or_zero(), dtype=dtype))
            self.register_buffer("input_std", torch.tensor(spec.std_or_one(), dtype=dtype))
            self.layers = build_sequential(spec, dtype, fold_normalisation=False)

        def forward(self, x):
            x = x.to(self.input_mean.dtype)
            return self.layers((x - self.input_mean) / self.input_std)


def build_sequential(spec, dtype=None, fold_normalisation=True):
    """nn.Sequential(Linear, [Tanh | ReLU], Linear, ...) holding spec's weights; with
    fold_normalisation the input normalisation is folded into the first Linear."""
    _require_torch()
    dtype = dtype or torch.float32
    mods = []
    for i, (w, b, act) in enumerate(spec.layers):
        if i == 0 and fold_normalisation and (spec.input_mean is not None or
                                              spec.input_std is not None):
            w = w / spec.std_or_one()[None, :]
            b = b - w @ spec.mean_or_zero()
        lin = nn.Linear(w.shape[1], w.shape[0]).to(dtype)
        with torch.no_grad():
            lin.weight.copy_(torch.tensor(w, dtype=dtype))
            lin.bias.copy_(torch.tensor(b, dtype=dtype))
        mods.append(lin)
        if act == "tanh":
            mods.append(nn.Tanh())
        elif act == "relu":
            mods.append(nn.ReLU())
    return nn.Sequential(*mods).eval()


def _meta_attributes(module, spec):
    """Sets meta_yaml, input_size, output_size and the scalar metadata keys as attributes."""
    module.meta_yaml = meta_text(spec)
    module.input_size = int(spec.input_size)
    module.output_size = int(spec.output_size)
    skipped = []
    for k, v in spec.meta.items():
        if k in STRUCTURE_KEYS[1:]:
            continue
        if not (isinstance(k, str) and k.isidentifier()) or hasattr(module, k) or \
                not isinstance(v, (bool, int, float, str)):
            skipped.append(str(k))
            continue
        if isinstance(v, int) and not isinstance(v, bool) and not -2**63 <= v < 2**63:
            skipped.append(str(k))
            continue
        setattr(module, k, v)
    return skipped


def export_torchscript(spec, out_path, float64=False):
    _require_torch()
    module = CassieMlp(spec, torch.float64 if float64 else torch.float32).eval()
    skipped = _meta_attributes(module, spec)
    scripted = torch.jit.script(module)
    text = meta_text(spec)
    tmp = out_path + ".tmp"
    torch.jit.save(scripted, tmp, _extra_files={"meta.yaml": text})
    os.replace(tmp, out_path)
    return skipped


def export_state_dict(spec, out_path, float64=False):
    _require_torch()
    seq = build_sequential(spec, torch.float64 if float64 else torch.float32)
    sd = seq.state_dict()
    # strings only, so that torch.load(..., weights_only=True) reads the file too
    sd._metadata[SD_META_KEY] = {
        "format": FORMAT,
        "activations": ",".join(spec.activations),
        "meta_yaml": meta_text(spec),
        "folded_normalisation": "true" if (spec.input_mean is not None or
                                           spec.input_std is not None) else "false",
    }
    tmp = out_path + ".tmp"
    torch.save(sd, tmp)
    os.replace(tmp, out_path)


def _is_torchscript(path):
    try:
        with zipfile.ZipFile(path) as z:
            return any(n.endswith("/constants.pkl") or "/code/" in n for n in z.namelist())
    except (zipfile.BadZipFile, OSError):
        return False


def _torch_load(path):
    _require_torch()
    if not os.path.exists(path):
        raise InteropError(f"'{path}' does not exist")
    if _is_torchscript(path):
        return torch.jit.load(path, map_location="cpu")
    try:
        # the whole pickle (a pickled nn.Sequential needs it): convert only files you trust
        return torch.load(path, map_location="cpu", weights_only=False)
    except Exception as e:  # pickle / zip errors of all kinds
        raise InteropError(f"'{path}' is not a torch file torch.load can read: {e}") from None


def load_policy(path, activations=None):
    """Loads a network file as an nn.Module in eval mode, ready for policy(x) with x of N x in.

    - a state_dict (export-state-dict's output, or any nn.Sequential MLP's state_dict): rebuilt
      as build_sequential() does, nn.Sequential(Linear, Tanh | ReLU, Linear, ...), in the
      state_dict's dtype. The activations come from the state_dict's
      `_metadata["cassie_irl"]["activations"]` (written by export-state-dict) or from
      `activations` (a list or "tanh,relu,linear", one per Linear layer).
    - a TorchScript file (export's output) or a pickled module: loaded as is.
    - a cassie_irl_mlp_v1 YAML file (.yaml / .yml): a float64 CassieMlp.
    The metadata of an export-state-dict file, as YAML text:
    torch.load(path)._metadata["cassie_irl"]["meta_yaml"].
    """
    _require_torch()
    if path.endswith((".yaml", ".yml")):
        return CassieMlp(read_yaml(path), torch.float64).eval()
    obj = _torch_load(path)
    if isinstance(obj, nn.Module):  # TorchScript modules are nn.Modules too
        return obj.eval()
    spec = spec_from_object(obj, path, _parse_activations(activations))
    sd, _ = _unwrap_state_dict(obj, path)
    dtype = next(v.dtype for v in sd.values() if v.is_floating_point())
    return build_sequential(spec, dtype)


# --------------------------------------------------------------- torch model -> MlpSpec (import)

_ACT_OF_MODULE = {"Tanh": "tanh", "ReLU": "relu"}
_NO_OP_MODULES = ("Identity",)


def _parse_activations(acts):
    if acts is None:
        return None
    if isinstance(acts, str):
        acts = [a.strip() for a in acts.split(",") if a.strip()]
    acts = [a.lower() for a in acts]
    for a in acts:
        if a not in ACTIVATIONS:
            raise InteropError(f"activation '{a}' is unknown (tanh | relu | linear)")
    return acts


def _to_numpy(t):
    return t.detach().cpu().to(torch.float64).numpy().copy()


def _type_name(m):
    return getattr(m, "original_name", None) if isinstance(m, torch.jit.ScriptModule) \
        else type(m).__name__


def _unwrap_state_dict(obj, path):
    """(flat str -> tensor dict, metadata dict or None) from a state_dict or checkpoint dict."""
    meta = getattr(obj, "_metadata", None)
    info = meta.get(SD_META_KEY) if isinstance(meta, dict) else None
    if isinstance(obj, dict):
        for wrapper in ("state_dict", "model_state_dict", "model"):
            inner = obj.get(wrapper)
            if isinstance(inner, dict) and inner and all(torch.is_tensor(v) for v in inner.values()):
                return _unwrap_state_dict(inner, path)
        return obj, info
    raise InteropError(f"'{path}' holds a {type(obj).__name__}, not a state_dict, an "
                       f"nn.Sequential or a TorchScript module")


_LINEAR_KEY = re.compile(r"^(.*?)(\d+)\.(weight|bias)$")


def _layers_from_state_dict(sd, path):
    """[(key_prefix, W tensor, b tensor or None)] in index order, with the shape checks."""
    groups = {}
    prefix_seen = None
    mean = std = None
    for key, value in sd.items():
        if not isinstance(key, str):
            raise InteropError(f"'{path}': key {key!r} is not a string; expected a state_dict")
        if not torch.is_tensor(value):
            raise InteropError(f"'{path}': '{key}' is a {type(value).__name__}, not a tensor")
        if key in ("input_mean", "input_std"):
            if key == "input_mean":
                mean = value
            else:
                std = value
            continue
        m = _LINEAR_KEY.match(key)
        if not m:
            raise InteropError(f"'{path}': key '{key}' is not the weight or bias of a Linear "
                               f"layer of an nn.Sequential (expected keys like 0.weight, 0.bias, "
                               f"2.weight, ...); only chains of Linear layers convert")
        prefix, idx, kind = m.group(1), int(m.group(2)), m.group(3)
        if prefix_seen is None:
            prefix_seen = prefix
        elif prefix != prefix_seen:
            raise InteropError(f"'{path}': key '{key}' does not share the prefix "
                               f"'{prefix_seen}' of the other layers")
        groups.setdefault(idx, {})[kind] = (key, value)
    if not groups:
        raise InteropError(f"'{path}': no Linear layer (no key like 0.weight) found")
    layers = []
    for idx in sorted(groups):
        g = groups[idx]
        if "weight" not in g:
            raise InteropError(f"'{path}': '{g['bias'][0]}' has no matching "
                               f"'{prefix_seen}{idx}.weight'")
        wkey, w = g["weight"]
        if not w.is_floating_point():
            raise InteropError(f"'{path}': '{wkey}' is of type {w.dtype}, not floating point")
        if w.dim() != 2:
            raise InteropError(f"'{path}': '{wkey}' has shape {tuple(w.shape)}; a Linear weight "
                               f"is 2-D (out, in)")
        b = None
        if "bias" in g:
            bkey, b = g["bias"]
            if not b.is_floating_point():
                raise InteropError(f"'{path}': '{bkey}' is of type {b.dtype}, not floating point")
            if tuple(b.shape) != (w.shape[0],):
                raise InteropError(f"'{path}': '{bkey}' has shape {tuple(b.shape)} but '{wkey}' "
                                   f"has {w.shape[0]} outputs")
        if layers:
            pkey, pw, _ = layers[-1]
            if w.shape[1] != pw.shape[0]:
                raise InteropError(f"'{path}': '{wkey}' has shape {tuple(w.shape)} (takes "
                                   f"{w.shape[1]} inputs) but '{pkey}' gives {pw.shape[0]} "
                                   f"outputs; the layers do not chain")
        layers.append((wkey, w, b))
    for key, v in (("input_mean", mean), ("input_std", std)):
        if v is not None and tuple(v.shape) != (layers[0][1].shape[1],):
            raise InteropError(f"'{path}': '{key}' has shape {tuple(v.shape)} but the first "
                               f"layer takes {layers[0][1].shape[1]} inputs")
    return layers, mean, std


def _finish(layers, acts, path, mean=None, std=None, meta=None):
    out = []
    for key, w, b in layers:
        wn = _to_numpy(w)
        bn = _to_numpy(b) if b is not None else np.zeros(wn.shape[0])
        if not (np.isfinite(wn).all() and np.isfinite(bn).all()):
            raise InteropError(f"'{path}': '{key}' (or its bias) holds a non-finite value")
        out.append([wn, bn])
    if len(acts) != len(out):
        raise InteropError(f"'{path}' has {len(out)} Linear layers "
                           f"({', '.join(k for k, _, _ in layers)}) but {len(acts)} activations "
                           f"are given ({','.join(acts)}); give one per Linear layer")
    spec = MlpSpec.__new__(MlpSpec)
    spec.layers = [(w, b, a) for (w, b), a in zip(out, acts)]
    spec.input_mean = _to_numpy(mean) if mean is not None else None
    spec.input_std = _to_numpy(std) if std is not None else None
    spec.meta = collections.OrderedDict(meta or {})
    spec.validate(f"'{path}'")
    return spec


def _walk_module(module, path, name=""):
    """Linear / activation children of a (possibly nested, possibly scripted) nn.Sequential, in
    order: [(name, "linear", module) | (name, "tanh"|"relu", None)]."""
    kind = _type_name(module)
    if kind == "Sequential":
        out = []
        for child_name, child in module.named_children():
            out += _walk_module(child, path, f"{name}.{child_name}" if name else child_name)
        return out
    if kind == "Linear":
        return [(name, "linear_layer", module)]
    if kind in _ACT_OF_MODULE:
        return [(name, _ACT_OF_MODULE[kind], None)]
    if kind in _NO_OP_MODULES:
        return []
    raise InteropError(f"'{path}': module '{name or '<root>'}' is a {kind}; only nn.Sequential "
                       f"chains of Linear, Tanh, ReLU (and Identity) convert")


def _spec_from_module(module, path, acts_given):
    kind = _type_name(module)
    mean = std = None
    meta = collections.OrderedDict()
    if kind == "CassieMlp":  # what export wrote
        mean, std = module.input_mean, module.input_std
        try:
            meta_yaml = module.meta_yaml
            meta.update(yaml.load(meta_yaml, Loader=_Loader) or {})
        except AttributeError:
            pass
        module = module.layers
        if float((mean != 0).sum()) == 0 and float((std != 1).sum()) == 0:
            mean = std = None
    elif kind != "Sequential":
        raise InteropError(f"'{path}' holds a module of type {kind}; only an nn.Sequential of "
                           f"Linear, Tanh, ReLU converts (save its Sequential, or its "
                           f"Sequential's state_dict, instead)")
    items = _walk_module(module, path)
    layers, acts = [], []
    for name, what, mod in items:
        if what == "linear_layer":
            prefix = f"{name}." if name else ""
            w = mod.weight
            b = getattr(mod, "bias", None)
            sd = {f"{prefix}weight": w}
            if b is not None:
                sd[f"{prefix}bias"] = b
            # reuse the shape checks, with the real key names
            checked, _, _ = _layers_from_state_dict(sd, path)
            if layers and checked[0][1].shape[1] != layers[-1][1].shape[0]:
                raise InteropError(f"'{path}': '{prefix}weight' has shape "
                                   f"{tuple(checked[0][1].shape)} (takes "
                                   f"{checked[0][1].shape[1]} inputs) but '{layers[-1][0]}' gives "
                                   f"{layers[-1][1].shape[0]} outputs; the layers do not chain")
            layers.append(checked[0])
            acts.append("linear")
        else:
            if not layers:
                raise InteropError(f"'{path}': module '{name}' ({what}) comes before the first "
                                   f"Linear layer")
            if acts[-1] != "linear":
                raise InteropError(f"'{path}': module '{name}' is a second activation after "
                                   f"'{layers[-1][0]}'")
            acts[-1] = what
    if not layers:
        raise InteropError(f"'{path}': the module holds no Linear layer")
    if acts_given is not None and acts_given != acts and len(acts_given) == len(acts):
        raise InteropError(f"'{path}': the module's activations are {','.join(acts)} but "
                           f"--activations says {','.join(acts_given)}")
    return _finish(layers, acts_given or acts, path, mean, std, meta)


def spec_from_object(obj, path, acts_given=None):
    """MlpSpec of a torch object: state_dict, nn.Sequential or TorchScript module."""
    if isinstance(obj, nn.Module):
        return _spec_from_module(obj, path, acts_given)
    sd, info = _unwrap_state_dict(obj, path)
    layers, mean, std = _layers_from_state_dict(sd, path)
    meta = collections.OrderedDict()
    acts = acts_given
    if isinstance(info, dict):
        meta.update(yaml.load(info.get("meta_yaml") or "{}", Loader=_Loader) or {})
        stored = _parse_activations(info.get("activations"))
        if acts is None:
            acts = stored
        elif stored is not None and stored != acts:
            raise InteropError(f"'{path}' records activations {','.join(stored)} but "
                               f"--activations says {','.join(acts)}")
    if acts is None:
        raise InteropError(f"'{path}' is a state_dict, which does not record its activations: "
                           f"give --activations with one of tanh|relu|linear per Linear layer "
                           f"({len(layers)} layers: {', '.join(k for k, _, _ in layers)})")
    return _finish(layers, acts, path, mean, std, meta)


def read_vector_file(path):
    """A normalisation vector from .npy, a .pt tensor, or text (commas/whitespace or YAML list)."""
    if not os.path.exists(path):
        raise InteropError(f"'{path}' does not exist")
    if path.endswith(".npy"):
        v = np.load(path)
    elif path.endswith((".pt", ".pth")):
        v = _torch_load(path)
        if not torch.is_tensor(v):
            raise InteropError(f"'{path}' does not hold a tensor")
        v = _to_numpy(v)
    else:
        with open(path) as f:
            text = f.read()
        try:
            node = yaml.load(text, Loader=_Loader)
        except yaml.YAMLError:
            node = None
        if isinstance(node, list):
            v = _number_list(node, f"'{path}'")
        else:
            tokens = [t for t in re.split(r"[\s,;]+", text.strip()) if t]
            try:
                v = np.array([float(t) for t in tokens], dtype=np.float64)
            except ValueError as e:
                raise InteropError(f"'{path}' is not a list of numbers: {e}") from None
    v = np.asarray(v, dtype=np.float64).reshape(-1)
    if v.size == 0:
        raise InteropError(f"'{path}' holds no numbers")
    return v


def _parse_meta_value(text):
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError:
        return text


# ------------------------------------------------------------------------------------ commands

def _random_inputs(spec, samples, seed):
    rng = np.random.default_rng(seed)
    u = rng.uniform(-1.0, 1.0, (samples, spec.input_size))
    return spec.mean_or_zero() + spec.std_or_one() * u


def _module_dtype(module):
    for t in list(module.parameters()) + list(module.buffers()):
        if t.is_floating_point():
            return t.dtype
    return torch.float32


def cmd_export(args):
    spec = read_yaml(args.file)
    skipped = export_torchscript(spec, args.out, args.float64)
    dtype = "float64" if args.float64 else "float32"
    print(f"{args.out}: TorchScript CassieMlp {spec.input_size}->"
          f"{'->'.join(str(w.shape[0]) for w, _, _ in spec.layers)} ({','.join(spec.activations)}), "
          f"{dtype}; metadata: {', '.join(str(k) for k in spec.meta) or 'none'}")
    if skipped:
        print(f"  (kept in meta_yaml / meta.yaml only, not as attributes: {', '.join(skipped)})")
    return 0


def cmd_export_state_dict(args):
    spec = read_yaml(args.file)
    export_state_dict(spec, args.out, args.float64)
    folded = " (normalisation folded into 0.weight / 0.bias)" if (
        spec.input_mean is not None or spec.input_std is not None) else ""
    print(f"{args.out}: state_dict of nn.Sequential, activations {','.join(spec.activations)}"
          f"{folded}; load with torch_interop.load_policy('{args.out}')")
    return 0


def cmd_import(args):
    _require_torch()
    obj = _torch_load(args.model)
    spec = spec_from_object(obj, args.model, _parse_activations(args.activations))
    if (args.input_mean is None) != (args.input_std is None):
        raise InteropError("give --input-mean and --input-std together")
    if args.input_mean is not None:
        spec.input_mean = read_vector_file(args.input_mean)
        spec.input_std = read_vector_file(args.input_std)
        spec.validate(f"'{args.model}' with --input-mean/--input-std")
    for kv in args.meta or []:
        if "=" not in kv:
            raise InteropError(f"--meta '{kv}' is not KEY=VALUE")
        k, v = kv.split("=", 1)
        if k in STRUCTURE_KEYS:
            raise InteropError(f"--meta cannot set '{k}'")
        spec.meta[k] = _parse_meta_value(v)
    if args.action_scale is not None:
        spec.meta["action_scale"] = float(args.action_scale)
    if args.kind is not None:
        spec.meta["kind"] = args.kind
    for k, v in (("input", args.input), ("obs_dim", args.obs_dim), ("act_dim", args.act_dim)):
        if v is not None:
            spec.meta[k] = v
    spec.meta.pop("format", None)
    if spec.meta.get("kind") == "reward":
        missing = [k for k in ("input", "obs_dim", "act_dim") if k not in spec.meta]
        if missing:
            raise InteropError(f"a reward file needs {', '.join(missing)} (--input, --obs-dim, "
                               f"--act-dim)")
        if spec.meta["input"] not in ("state_action", "state"):
            raise InteropError(f"input must be state_action or state, got '{spec.meta['input']}'")
        n = int(spec.meta["obs_dim"]) + (int(spec.meta["act_dim"])
                                         if spec.meta["input"] == "state_action" else 0)
        if spec.input_size != n or spec.output_size != 1:
            raise InteropError(f"the network maps {spec.input_size} -> {spec.output_size} but a "
                               f"{spec.meta['input']} reward of obs_dim {spec.meta['obs_dim']}, "
                               f"act_dim {spec.meta['act_dim']} maps {n} -> 1")
    elif "action_scale" not in spec.meta:
        print("note: no action_scale; loadImitationPolicyFile (the policy node) needs one "
              "(--action-scale)", file=sys.stderr)
    write_yaml(spec, args.out,
               comment=f"converted by scripts/torch_interop.py import from "
                       f"{os.path.basename(args.model)}")
    print(f"{args.out}: {FORMAT} {spec.input_size}->"
          f"{'->'.join(str(w.shape[0]) for w, _, _ in spec.layers)} ({','.join(spec.activations)})"
          f"{', normalised input' if spec.input_mean is not None else ''}; metadata: "
          f"{', '.join(f'{k}' for k in spec.meta) or 'none'}")
    return 0


def cmd_check(args):
    _require_torch()
    spec = read_yaml(args.file)
    module = load_policy(args.model)
    dtype = _module_dtype(module)
    x = torch.tensor(_random_inputs(spec, args.samples, args.seed), dtype=dtype)
    with torch.no_grad():
        y_torch = module(x)
    y_torch = y_torch.detach().to(torch.float64).numpy()
    y_yaml = spec.evaluate(x.to(torch.float64).numpy())
    if y_torch.shape != y_yaml.shape:
        raise InteropError(f"'{args.model}' gives outputs of shape {y_torch.shape}, "
                           f"'{args.file}' of {y_yaml.shape}")
    diff = np.abs(y_torch - y_yaml)
    worst = float(diff.max())
    where = np.unravel_index(int(diff.argmax()), diff.shape)
    scale = float(np.abs(y_yaml).max())
    ok = worst <= args.tolerance and math.isfinite(worst)
    print(f"{args.file} vs {args.model} ({str(dtype).replace('torch.', '')}), {args.samples} "
          f"samples of {spec.input_size} inputs -> {spec.output_size} outputs: worst absolute "
          f"difference {worst:.3e} (sample {where[0]}, output {where[1]}; largest |output| "
          f"{scale:.3g}) {'<=' if ok else '>'} {args.tolerance:g}: {'OK' if ok else 'FAILED'}")
    return 0 if ok else 1


def cmd_write_probe(args):
    spec = read_yaml(args.file)
    x = _random_inputs(spec, args.samples, args.seed)
    y = spec.evaluate(x)
    tmp = args.probe + ".tmp"
    with open(tmp, "w") as f:
        if not args.no_header:
            f.write(",".join([f"in_{i}" for i in range(spec.input_size)] +
                             [f"out_{i}" for i in range(spec.output_size)]) + "\n")
        for xi, yi in zip(x, y):
            f.write(",".join(format_number(v) for v in list(xi) + list(yi)) + "\n")
    os.replace(tmp, args.probe)
    print(f"{args.probe}: {args.samples} rows of {spec.input_size} inputs + {spec.output_size} "
          f"outputs (seed {args.seed})")
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(
        description="PyTorch interop for cassie_irl_mlp_v1 network files (see the module "
                    "docstring: scripts/torch_interop.py --help-format)")
    p.add_argument("--help-format", action="store_true", help="print the full documentation")
    sub = p.add_subparsers(dest="cmd")
    e = sub.add_parser("export", help="YAML -> TorchScript module")
    e.add_argument("file")
    e.add_argument("out")
    e.add_argument("--float64", action="store_true", help="double precision (default float32)")
    s = sub.add_parser("export-state-dict", help="YAML -> state_dict of an nn.Sequential")
    s.add_argument("file")
    s.add_argument("out")
    s.add_argument("--float64", action="store_true")
    i = sub.add_parser("import", help="state_dict / nn.Sequential / TorchScript -> YAML")
    i.add_argument("model")
    i.add_argument("out")
    i.add_argument("--activations", help="one per Linear layer, e.g. tanh,tanh,linear")
    i.add_argument("--action-scale", type=float)
    i.add_argument("--kind", choices=("policy", "reward"))
    i.add_argument("--input", choices=("state_action", "state"), help="a reward's input")
    i.add_argument("--obs-dim", type=int)
    i.add_argument("--act-dim", type=int)
    i.add_argument("--meta", action="append", metavar="KEY=VALUE",
                   help="extra top-level metadata (value read as YAML); repeatable")
    i.add_argument("--input-mean", metavar="FILE")
    i.add_argument("--input-std", metavar="FILE")
    c = sub.add_parser("check", help="compare YAML (numpy float64) with a torch file")
    c.add_argument("file")
    c.add_argument("model")
    c.add_argument("--samples", type=int, default=100)
    c.add_argument("--seed", type=int, default=0)
    c.add_argument("--tolerance", type=float, default=TOLERANCE)
    w = sub.add_parser("write-probe", help="random inputs and the YAML's outputs to CSV")
    w.add_argument("file")
    w.add_argument("probe")
    w.add_argument("--samples", type=int, default=50)
    w.add_argument("--seed", type=int, default=0)
    w.add_argument("--no-header", action="store_true")
    args = p.parse_args(argv)
    if args.help_format:
        print(__doc__)
        return 0
    if args.cmd is None:
        p.print_usage(sys.stderr)
        return 2
    if getattr(args, "samples", 1) < 1:
        p.error("--samples must be >= 1")
    try:
        return {"export": cmd_export, "export-state-dict": cmd_export_state_dict,
                "import": cmd_import, "check": cmd_check,
                "write-probe": cmd_write_probe}[args.cmd](args)
    except InteropError as err:
        print(f"torch_interop.py {args.cmd}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
