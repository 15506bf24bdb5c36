#!/usr/bin/env python3
"""Writes three of the scene fuzzer's seeds into tests/fuzz/corpus/scene/: a chain of 3,000 nodes (one triangle at its
root), 50 nodes sharing one mesh across two scenes with a zero-scaled one, and a textured triangle whose PNG is a
data: URI. python3 tests/fuzz/make_scene_seeds.py"""
import json, base64, struct
import os
out=os.path.join(os.path.dirname(os.path.abspath(__file__)), 'corpus', 'scene') + '/'
tri = struct.pack('<9f', 0,0,0, 1,0,0, 0,1,0)
uri = 'data:application/octet-stream;base64,' + base64.b64encode(tri).decode()
def doc(nodes, scenes, extra={}):
    d = {"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":uri}],
         "bufferViews":[{"buffer":0,"byteLength":36}],
         "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
         "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
         "nodes":nodes,"scenes":scenes}
    d.update(extra); return d
# a deep chain of 3,000 nodes, the triangle at the root
n=3000
nodes=[{"name":"n%d"%i,"children":[i+1],"translation":[0,0.001,0]} for i in range(n-1)]+[{"name":"last"}]
nodes[0]["mesh"]=0
json.dump(doc(nodes,[{"nodes":[0]}]), open(out+'deep_chain.gltf','w'))
# shared meshes on many nodes, several scenes, a zero scale
nodes=[{"name":"m%d"%i,"mesh":0,"translation":[i,0,0]} for i in range(50)]+[{"name":"hidden","mesh":0,"scale":[0,0,0]},{"name":"elsewhere","mesh":0}]
json.dump(doc(nodes,[{"nodes":list(range(51))},{"nodes":[51]}],{"scene":0}), open(out+'shared_meshes_scenes.gltf','w'))
# a data: URI image (a 1x1 PNG) on a textured triangle
png=base64.b64decode('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR42mP8z8DwHwAFBQIAX8jx0gAAAABJRU5ErkJggg==')
uv=struct.pack('<6f',0,0,1,0,0,1)
buf=tri+uv
d=doc([{"name":"tex","mesh":0}],[{"nodes":[0]}])
d["buffers"]=[{"byteLength":len(buf),"uri":'data:application/octet-stream;base64,'+base64.b64encode(buf).decode()}]
d["bufferViews"]=[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24}]
d["accessors"].append({"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"})
d["images"]=[{"uri":"data:image/png;base64,"+base64.b64encode(png).decode()}]
d["textures"]=[{"source":0}]
d["materials"]=[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}]
d["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"]=1
d["meshes"][0]["primitives"][0]["material"]=0
json.dump(d, open(out+'data_uri_image.gltf','w'))
