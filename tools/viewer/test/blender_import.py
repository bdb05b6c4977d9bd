"""Imports coerce's glTF binaries with Blender's own glTF importer (the `bpy` module from PyPI,
Python 3.11) and prints what Blender made of each: objects, vertices, shape keys (the morph
targets), colour attributes and image textures. Exits 1 if a file fails to import or has no
mesh. Not run in CI (bpy is a 350 MB download); usage:

    python3 -m venv /tmp/bpy && /tmp/bpy/bin/pip install bpy==4.2.0
    /tmp/bpy/bin/python tools/viewer/test/blender_import.py FILE.glb...
"""
import sys

import bpy


def main(paths):
    failed = 0
    for path in paths:
        bpy.ops.wm.read_factory_settings(use_empty=True)
        try:
            result = bpy.ops.import_scene.gltf(filepath=path)
        except RuntimeError as e:
            print(f"{path}: import failed: {e}")
            failed += 1
            continue
        meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
        parts = []
        for o in meshes:
            m = o.data
            keys = len(m.shape_keys.key_blocks) - 1 if m.shape_keys else 0
            colors = [a.name for a in m.color_attributes]
            images = sorted(
                {n.image.name for mat in m.materials if mat and mat.use_nodes for n in mat.node_tree.nodes if n.type == "TEX_IMAGE" and n.image}
            )
            parts.append(f"{o.name}: {len(m.vertices)} vertices, {len(m.polygons)} faces, {keys} shape keys, colours {colors}, textures {images}, uv layers {len(m.uv_layers)}")
        actions = len(bpy.data.actions)
        print(f"{path}: {result}, {len(meshes)} meshes, {actions} actions; " + "; ".join(parts))
        if not meshes:
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    argv = sys.argv[1:]
    if not argv:
        print(__doc__)
        sys.exit(2)
    sys.exit(main(argv))
