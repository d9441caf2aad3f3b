#!/usr/bin/env python3
"""Writes blender_encode_bin_golden.fbx with Blender's own FBX binary encoder (io_scene_fbx/encode_bin.py,
shipped by Debian's blender package). tests/core/fbx_binary_test.cpp builds the same record tree with
zoo::fbx::FbxBinaryWriter and requires identical bytes. Arrays stay <= 128 bytes so that encode_bin does not
zlib-compress them (compressed bytes would depend on the zlib build; compression is tested by round trip).

Run: python3 tests/data/fbx/make_golden.py   (rewrites the file next to this script)
"""
import os
import sys

ADDON = "/usr/share/blender/scripts/addons/io_scene_fbx"
sys.path.insert(0, ADDON)
import encode_bin  # noqa: E402  (falls back to a plain 'import data_types')
from encode_bin import FBXElem  # noqa: E402


def elem(parent, name):
    e = FBXElem(name)
    if parent is not None:
        parent.elems.append(e)
    return e


root = FBXElem(b"")
hdr = elem(root, b"FBXHeaderExtension")
elem(hdr, b"FBXHeaderVersion").add_int32(1003)
elem(hdr, b"FBXVersion").add_int32(7400)
elem(hdr, b"Empty")  # no properties, not the last child: gets a null record
t = elem(hdr, b"Types")
t.add_bool(True)
t.add_int16(-2)
t.add_int32(-3)
t.add_int64(1 << 40)
t.add_float32(1.5)
t.add_float64(-2.25)
t.add_string(b"cow\x00\x01Model")
t.add_bytes(b"\x00\xff\x10")
elem(root, b"FileId").add_bytes(b"FooBar")          # replaced by encode_bin's fixed FileId
elem(root, b"CreationTime").add_string(b"today")    # replaced by encode_bin's fixed time
arr = elem(root, b"Arrays")
elem(arr, b"Floats").add_float32_array([1.0, 2.5, -3.0])
elem(arr, b"Doubles").add_float64_array([0.1, 0.2])
elem(arr, b"Ints").add_int32_array([0, -1, 2147483647])
elem(arr, b"Longs").add_int64_array([-5, 1 << 50])
elem(arr, b"Bools").add_bool_array([1, 0, 1])
elem(arr, b"NoInts").add_int32_array([])
elem(arr, b"Sixteen").add_float64_array([float(i) for i in range(16)])  # exactly 128 bytes: still raw
objs = elem(root, b"Objects")
st = elem(objs, b"AnimationStack")
st.add_int64(7)
st.add_string(b"Take\x00\x01AnimStack")
st.add_string(b"")
ly = elem(objs, b"AnimationLayer")  # has properties and no children; quirk, but last child: no null record
ly.add_int64(8)
ly.add_string(b"Take\x00\x01AnimLayer")
ly.add_string(b"")
ly2 = elem(objs, b"AnimationLayer")
ly2.add_int64(9)
ly2.add_string(b"")
ly2.add_string(b"")
elem(objs, b"Model").add_int64(10)
nest = elem(root, b"Nested")
a = elem(nest, b"A")
b = elem(a, b"B")
elem(b, b"C").add_int32(1)
elem(nest, b"Empty2")  # no properties but the last child: no null record
elem(root, b"Last")    # last top-level record, no properties: no null record

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "blender_encode_bin_golden.fbx")
encode_bin.write(out, root, 7400)
print("wrote", out, os.path.getsize(out), "bytes")
