#!/usr/bin/python3
"""Writes the checkpoint fixtures of tests/test_checkpoint.cpp into tests/fixtures/checkpoint.

Needs Debian's python3-torch (apt-get install python3-torch) and numpy; the test suite
itself never runs Python. Run from the repository root:

    /usr/bin/python3 tools/make_checkpoint_fixture.py [../shared/golden/detweights.py]

The good files are written by torch.save itself; the malformed ones start from a
torch.save file and change one thing (keeping the zip CRCs valid where the fault
must be met past the zip layer).
"""
import collections
import importlib.util
import io
import os
import struct
import sys
import zipfile
import zlib

import torch

OUT = os.path.join("tests", "fixtures", "checkpoint")


def detweights(path):
    spec = importlib.util.spec_from_file_location("detweights", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def save(obj, name, protocol=2):
    torch.save(obj, os.path.join(OUT, name), pickle_protocol=protocol)


def nested():
    """Every dtype, a transposed view, two views of one storage, one tensor under two
    keys, a Parameter, an empty tensor; wrapped as {'model': …} with DataParallel keys;
    pickled with protocol 2 (torch's default) and 4 (frames, memoize, stack globals)."""
    full = torch.arange(10, dtype=torch.float32) * 1.5
    shared = torch.tensor([0.25, -0.5, 0.75], dtype=torch.float32)
    sd = collections.OrderedDict()
    sd["conv.weight"] = torch.arange(24, dtype=torch.float32).reshape(2, 3, 2, 2) * 0.25 - 1
    sd["conv.bias"] = torch.tensor([0.5, -1.25], dtype=torch.float16)
    sd["half"] = torch.tensor([5.960464477539063e-08, 65504.0, float("-inf"), 1 / 3, -0.0], dtype=torch.float16)
    sd["bf16"] = torch.tensor([1.5, -0.0078125, 3.0e38], dtype=torch.bfloat16)
    sd["f64"] = torch.tensor([0.1, -2.5], dtype=torch.float64)
    sd["i32"] = torch.tensor([-5, 7], dtype=torch.int32)
    sd["u8"] = torch.tensor([0, 200, 255], dtype=torch.uint8)
    sd["flags"] = torch.tensor([True, False, True])
    sd["bn.running_mean"] = torch.tensor([0.1, 0.2, 0.3])
    sd["bn.running_var"] = torch.tensor([1.0, 2.0, 3.0])
    sd["bn.num_batches_tracked"] = torch.tensor(42, dtype=torch.int64)
    sd["big"] = torch.tensor([-(2 ** 40), 2 ** 40 + 3], dtype=torch.int64)
    sd["transposed"] = torch.arange(12, dtype=torch.float32).reshape(3, 4).t()
    sd["full"] = full
    sd["every_other"] = full[1::2]
    sd["layer.norm3.weight"] = shared
    sd["layer.downsample.1.weight"] = shared
    sd["param"] = torch.nn.Parameter(torch.tensor([3.0, 4.0]))
    sd["empty"] = torch.zeros(0, 3)
    sd = collections.OrderedDict(("module." + k, v) for k, v in sd.items())
    meta = {"epoch": 3, "lr": 2.5e-4, "betas": (0.9, 0.999), "name": "fixture", "flags": [True, False, None],
            "big": 2 ** 40 + 3, "neg": -7, "nested": {"a": [1, {"b": ()}]}}
    save({"model": sd, "meta": meta, "step": 12}, "nested.pth")
    save({"model": sd, "meta": meta, "step": 12}, "protocol4.pth", protocol=4)


class Block(torch.nn.Module):
    """A RAFT-style residual skip: norm3 is also downsample.1 (docs/release-conventions.md#shared-state-dict-keys)."""

    def __init__(self):
        super().__init__()
        self.conv1 = torch.nn.Conv2d(2, 4, 3)
        self.norm3 = torch.nn.BatchNorm2d(4)
        self.downsample = torch.nn.Sequential(torch.nn.Conv2d(2, 4, 1), self.norm3)


def block(dw):
    """Filled with the deterministic-weights recipe; the shared norm holds downsample.1's values."""
    b = Block()
    with torch.no_grad():
        for key, t in b.state_dict(keep_vars=True).items():
            recipe_key = key.replace("norm3.", "downsample.1.")
            t.copy_(torch.from_numpy(dw.tensor_for(recipe_key, tuple(t.shape))))
    return b


def rewrite(source, name, change):
    """Copies a zip entry by entry through change(entry_name, data) -> data (None drops it)."""
    with zipfile.ZipFile(os.path.join(OUT, source)) as zin, \
            zipfile.ZipFile(os.path.join(OUT, name), "w", zipfile.ZIP_STORED) as zout:
        for info in zin.infolist():
            data = change(info.filename, zin.read(info.filename))
            if data is not None:
                zout.writestr(info.filename, data)


def patch(entry, data, old, new):
    """Replaces the one occurrence of `old` in the pickle."""
    if not entry.endswith("data.pkl"):
        return data
    assert data.count(old) == 1, (entry, old)
    return data.replace(old, new)


def zip64(source, name):
    """The same entries, every size and offset in ZIP64 extra fields (as archives over 4 GB
    need), with a ZIP64 end record and a saturated classic one."""
    with zipfile.ZipFile(os.path.join(OUT, source)) as zin:
        entries = [(i.filename.encode(), zin.read(i.filename)) for i in zin.infolist()]
    out, central = io.BytesIO(), io.BytesIO()
    for fname, data in entries:
        offset = out.tell()
        crc = zlib.crc32(data)
        extra = struct.pack("<HHQQ", 1, 16, len(data), len(data))
        out.write(struct.pack("<IHHHHHIIIHH", 0x04034B50, 45, 0, 0, 0, 0, crc, 0xFFFFFFFF, 0xFFFFFFFF,
                              len(fname), len(extra)) + fname + extra + data)
        cextra = struct.pack("<HHQQQ", 1, 24, len(data), len(data), offset)
        central.write(struct.pack("<IHHHHHHIIIHHHHHII", 0x02014B50, 45, 45, 0, 0, 0, 0, crc, 0xFFFFFFFF,
                                  0xFFFFFFFF, len(fname), len(cextra), 0, 0, 0, 0, 0xFFFFFFFF) + fname + cextra)
    cd_offset, cd = out.tell(), central.getvalue()
    out.write(cd)
    z64 = out.tell()
    out.write(struct.pack("<IQHHIIQQQQ", 0x06064B50, 44, 45, 45, 0, 0, len(entries), len(entries), len(cd), cd_offset))
    out.write(struct.pack("<IIQI", 0x07064B50, 0, z64, 1))
    out.write(struct.pack("<IHHHHIIH", 0x06054B50, 0, 0, 0xFFFF, 0xFFFF, 0xFFFFFFFF, 0xFFFFFFFF, 0))
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(out.getvalue())


def safetensors(name):
    """Written by hand after the format's specification (no safetensors package in Debian)."""
    tensors = [("a", "F32", [2, 2], struct.pack("<4f", 1.0, -2.0, 3.5, 0.25)),
               ("b", "F16", [3], struct.pack("<3e", 0.5, -1.0, 2.0)),
               ("c", "I64", [], struct.pack("<q", -9))]
    header, offset, data = {"__metadata__": {"format": "pt", "made_by": "make_checkpoint_fixture.py"}}, 0, b""
    for key, dtype, shape, raw in tensors:
        header[key] = {"dtype": dtype, "shape": shape, "data_offsets": [offset, offset + len(raw)]}
        offset += len(raw)
        data += raw
    import json
    text = json.dumps(header).encode()
    text += b" " * (-len(text) % 8)
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + data)


class Evil:
    def __reduce__(self):
        return (os.system, ("echo this must never run",))


def main():
    dw = detweights(sys.argv[1] if len(sys.argv) > 1 else os.path.join("..", "shared", "golden", "detweights.py"))
    os.makedirs(OUT, exist_ok=True)
    nested()
    b = block(dw)
    save(b.state_dict(), "bare.pth")
    save({"state_dict": torch.nn.DataParallel(b).state_dict(), "epoch": 1}, "state_dict.pth")
    with zipfile.ZipFile(os.path.join(OUT, "nested.pth")) as zin, \
            zipfile.ZipFile(os.path.join(OUT, "deflated.pth"), "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            zout.writestr(info.filename, zin.read(info.filename))
    zip64("nested.pth", "zip64.pth")
    safetensors("tiny.safetensors")

    save({"model": {"w": torch.ones(2)}, "hook": Evil()}, "forbidden_global.pth")
    save({"w": torch.ones(2, dtype=torch.complex64)}, "unknown_dtype.pth")
    rewrite("bare.pth", "short_storage.pth", lambda n, d: d[:-4] if n.endswith("/data/0") else d)
    rewrite("bare.pth", "bad_opcode.pth", lambda n, d: d[:2] + b"\xff" + d[3:] if n.endswith("data.pkl") else d)
    rewrite("bare.pth", "truncated_pickle.pth", lambda n, d: d[:len(d) // 2] if n.endswith("data.pkl") else d)
    save(collections.OrderedDict(w=torch.ones(3)), "three.pth")
    two40 = b"\x8a\x06" + (2 ** 40).to_bytes(6, "little")  # LONG1: the int 2**40
    rewrite("three.pth", "huge_shape.pth", lambda n, d: patch(n, d, b"QK\x00K\x03\x85", b"QK\x00" + two40 + b"\x85"))
    rewrite("three.pth", "huge_storage.pth", lambda n, d: patch(n, d, b"K\x03tq", two40 + b"tq"))
    os.remove(os.path.join(OUT, "three.pth"))


if __name__ == "__main__":
    main()
