"""Luz: an OpenCL Whitted ray tracer checked against a double-precision reference.

    import luz
    luz.devices()                                   # the OpenCL devices, as dicts
    img = luz.render("scene.json", width=640, height=480)   # float32 (480, 640, 4), linear RGBA
    img, stats = luz.render(scene_dict, samples=2, return_stats=True)
    part = luz.render("scene.json", crop=(x0, y0, x1, y1))   # those pixels of the full frame, bit for bit
    report = luz.verify("scene.json", pixels=1000)  # what `luz verify` prints, as a dict
    report["passed"], report["psnr"], report["worst"][0]   # the verdict, a metric, the worst pixel
    luz.info("scene.json")["build_options"]               # what `luz info` prints, as a dict

Scenes are a file name (.json, .nff, .obj), a dict in the JSON format (docs/scene-format.md),
a luz.Scene, or None (the default scene). Bad input raises luz.Error naming the file and line.
"""
from ._luz import Error, Scene, __version__, devices, info, render, verify

__all__ = ["Error", "Scene", "__version__", "devices", "info", "render", "verify"]
