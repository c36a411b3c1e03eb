#!/usr/bin/env python3
"""Writes a .gltf whose root node has N children, each placing the same one-triangle mesh (its
buffer embedded): the shape of a plant or city model exported node by node, for the large-file
tests. Usage: flat_gltf.py N FILE"""
import base64
import struct
import sys

n, out = int(sys.argv[1]), sys.argv[2]
buffer = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 2) + b"\0\0"
side = int(n ** 0.5) + 1
with open(out, "w") as f:
    f.write('{"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"children":[')
    f.write(",".join(str(i + 1) for i in range(n)))
    f.write("]}")
    for i in range(n):
        f.write(',{"mesh":0,"translation":[%d,0,%d]}' % (i % side * 2, i // side * 2))
    f.write('],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],'
            '"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},'
            '{"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}],'
            '"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],'
            '"buffers":[{"byteLength":%d,"uri":"data:application/octet-stream;base64,%s"}]}'
            % (len(buffer), base64.b64encode(buffer).decode()))
