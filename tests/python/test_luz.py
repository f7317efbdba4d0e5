"""`import luz`: devices, renders to NumPy equal to the CLI's, dict scenes, verify, errors.

Run by ctest (tests/python/CMakeLists.txt), which puts build/python first on PYTHONPATH and names
build/luz in LUZ_BINARY.
"""
import json
import os
import struct
import subprocess
import zlib

import numpy as np
import pytest

import luz

SOURCE = os.environ["LUZ_SOURCE_DIR"]
LUZ = os.environ["LUZ_BINARY"]


# A scene as a Python dict: scenes/seed/02-diffuse.json without its comments (JSON has none).
DIFFUSE = {
    "camera": {"eye": [0, 2, 7], "look_at": [0, 0.7, 0], "fov": 40, "width": 320, "height": 240},
    "background": 0.05,
    "ambient": 0.1,
    "materials": {
        "floor": {"ka": 0.6, "kd": 0.6, "ks": 0},
        "clay": {"ka": [0.8, 0.5, 0.3], "kd": [0.8, 0.5, 0.3], "ks": 0},
    },
    "lights": [{"type": "point", "position": [-4, 6, 4], "intensity": 1.0}],
    "objects": [
        {"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"},
        {"type": "sphere", "centre": [-1.9, 0.8, 0], "radius": 0.8, "material": "clay"},
        {"type": "cylinder", "base": [0, 0, 0], "apex": [0, 1.4, 0], "radius": 0.6, "material": "clay"},
        {"type": "cone", "base": [1.9, 0, 0], "base_radius": 0.7, "apex": [1.9, 1.5, 0], "apex_radius": 0,
         "material": "clay"},
    ],
}


def source(path):
    return os.path.join(SOURCE, path)


def read_exr(path, alpha=False):
    """The EXR files Luz writes (host/image/exr_file.cpp): scanlines of float R, G, B (and A with
    --alpha), ZIP-compressed in blocks of 16 lines. Read here with zlib alone, so that the
    comparison needs no EXR package."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:4] == b"\x76\x2f\x31\x01", "not an OpenEXR file"
    at, header = 8, {}
    while data[at] != 0:
        name_end = data.index(b"\0", at)
        type_end = data.index(b"\0", name_end + 1)
        size = struct.unpack_from("<i", data, type_end + 1)[0]
        header[data[at:name_end].decode()] = data[type_end + 5:type_end + 5 + size]
        at = type_end + 5 + size
    at += 1
    channels, c = [], header["channels"]
    while c[0] != 0:
        end = c.index(b"\0")
        channels.append((c[:end].decode(), struct.unpack_from("<i", c, end + 1)[0]))
        c = c[end + 17:]
    assert all(kind == 2 for _, kind in channels), f"float channels expected, not {channels}"
    assert header["compression"] == b"\x03", "ZIP compression expected"
    x0, y0, x1, y1 = struct.unpack("<4i", header["dataWindow"])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    blocks = (height + 15) // 16
    offsets = struct.unpack_from(f"<{blocks}Q", data, at)
    image = np.zeros((height, width, len(channels)), dtype=np.float32)
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        raw = np.frombuffer(zlib.decompress(data[offset + 8:offset + 8 + size]), dtype=np.uint8)
        t = (np.cumsum(raw.astype(np.int64) - 128) + 128) % 256  # undo the predictor (t[0] kept: the -128 +128 cancel)
        t[0] = raw[0]
        t = t.astype(np.uint8)
        half = (len(t) + 1) // 2
        bytes_ = np.empty_like(t)
        bytes_[0::2], bytes_[1::2] = t[:half], t[half:]
        lines = min(16, height - (y - y0))
        rows = bytes_.view("<f4").reshape(lines, len(channels), width)
        image[y - y0:y - y0 + lines] = rows.transpose(0, 2, 1)
    order = [name for name, _ in channels]  # alphabetical in the file: B, G, R
    return image[..., [order.index(c) for c in ("RGBA" if alpha else "RGB")]]


def test_devices_lists_each_device_with_its_fields():
    devices = luz.devices()
    assert devices, "the suite runs on a machine with an OpenCL device (PoCL)"
    for d in devices:
        assert set(d) >= {"index", "name", "platform", "type", "compute_units", "global_memory", "fp64"}
    assert [d["index"] for d in devices] == list(range(len(devices)))


def test_render_gives_a_float_rgba_array_equal_to_the_cli_image(tmp_path):
    scene = source("scenes/seed/02-diffuse.json")
    image = luz.render(scene, width=40, height=30)
    assert image.shape == (30, 40, 4)
    assert image.dtype == np.float32
    assert np.all(image[..., 3] == 1.0)
    out = tmp_path / "cli.exr"
    subprocess.run([LUZ, "render", scene, "--width", "40", "--height", "30", "-o", str(out), "--quiet"], check=True)
    cli = read_exr(out)
    assert np.array_equal(image[..., :3], cli), f"max difference {np.max(np.abs(image[..., :3] - cli))}"


def test_alpha_is_the_coverage_the_cli_writes(tmp_path):
    scene = source("scenes/seed/07-mirror.json")
    image = luz.render(scene, width=40, height=30, samples=2, alpha=True)
    out = tmp_path / "cli.exr"
    subprocess.run([LUZ, "render", scene, "--width", "40", "--height", "30", "--samples", "2", "--alpha", "-o", str(out),
                    "--quiet"], check=True)
    assert np.array_equal(image, read_exr(out, alpha=True))
    coverage = image[..., 3]
    assert set(np.unique(coverage)) <= {0.0, 0.25, 0.5, 0.75, 1.0}
    assert np.any(coverage == 0.0) and np.any(coverage == 1.0), "the mirror scene shows background and geometry"
    reference = luz.render(scene, width=40, height=30, samples=2, alpha=True, engine="reference")
    assert np.array_equal(reference[..., 3], coverage)


def same_bits(a, b):
    return a.shape == b.shape and np.array_equal(a.view(np.uint32), b.view(np.uint32))


def test_crop_is_the_full_renders_region_bit_for_bit_and_the_cli_crop(tmp_path):
    scene = source("scenes/seed/07-mirror.json")
    full = luz.render(scene, width=40, height=30, samples=2, alpha=True)
    region, stats = luz.render(scene, width=40, height=30, samples=2, alpha=True, crop=(7, 5, 33, 26), return_stats=True)
    assert region.shape == (21, 26, 4)
    assert same_bits(region, full[5:26, 7:33])
    assert stats["pixels_rendered"] == 21 * 26
    out = tmp_path / "cli.exr"
    subprocess.run([LUZ, "render", scene, "--width", "40", "--height", "30", "--samples", "2", "--alpha",
                    "--crop", "7,5,33,26", "-o", str(out), "--quiet"], check=True)
    assert same_bits(region, read_exr(out, alpha=True))
    reference = luz.render(scene, width=40, height=30, engine="reference")
    assert same_bits(luz.render(scene, width=40, height=30, engine="reference", crop=(7, 5, 33, 26)), reference[5:26, 7:33])


def test_a_bad_crop_raises_naming_it():
    with pytest.raises(luz.Error, match=r"settings\.crop: the region 0,0,50,10 leaves the 40x30 frame"):
        luz.render(None, width=40, height=30, crop=(0, 0, 50, 10))
    with pytest.raises(luz.Error, match=r"settings\.crop: the region 5,5,5,9 is empty"):
        luz.render(None, width=40, height=30, crop=(5, 5, 5, 9))
    with pytest.raises(ValueError, match="crop: expected four integers"):
        luz.render(None, width=40, height=30, crop=(0, 0, 10))


def test_render_with_stats_counts_the_eye_rays():
    image, stats = luz.render(None, width=24, height=16, samples=2, return_stats=True)
    assert image.shape == (16, 24, 4)
    assert stats["engine"] == "kernels"
    assert stats["rays"]["eye"] == 24 * 16 * 4
    assert stats["rays"]["total"] == sum(stats["rays"][k] for k in ("eye", "shadow", "reflected", "refracted"))


def test_a_dict_scene_renders_as_the_seed_file_it_was_copied_from():
    from_file = luz.render(source("scenes/seed/02-diffuse.json"), width=32, height=24)
    from_dict = luz.render(DIFFUSE, width=32, height=24)
    assert np.array_equal(from_file, from_dict)
    assert luz.Scene(DIFFUSE).source == "<dict>"


def test_camera_settings_equal_the_same_camera_in_the_scene():
    scene = DIFFUSE
    moved = json.loads(json.dumps(scene))
    moved["camera"].update({"eye": [1.0, 2.0, 6.0], "look_at": [0.0, 0.5, 0.0], "fov": 50.0})
    overridden = luz.render(scene, width=32, height=24, eye=(1, 2, 6), look_at=(0, 0.5, 0), fov=50)
    assert np.array_equal(overridden, luz.render(moved, width=32, height=24))
    assert not np.array_equal(overridden, luz.render(scene, width=32, height=24))


def test_reference_engine_is_close_to_the_kernels():
    scene = source("scenes/seed/02-diffuse.json")
    kernels = luz.render(scene, width=32, height=24)
    reference = luz.render(scene, width=32, height=24, engine="reference", threads=2)
    assert reference.shape == kernels.shape
    assert np.max(np.abs(kernels - reference)) < 1e-3


def test_progress_is_called_and_false_cancels():
    calls = []
    luz.render(None, width=64, height=48, progress=lambda done, total: calls.append((done, total)))
    assert calls and calls[-1][0] == calls[-1][1]
    # 320×256: 20 tiles of 64×64 on a CPU; cancelled after the first, some stay unrendered.
    image, stats = luz.render(None, width=320, height=256, return_stats=True, progress=lambda done, total: False)
    assert stats["cancelled"]
    assert stats["rays"]["eye"] < 320 * 256 * 4
    assert np.all(image[-1, :, :3] == 0), "the last row is black"


def test_an_exception_in_progress_reaches_the_caller():
    def boom(done, total):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        luz.render(None, width=32, height=24, progress=boom)


def test_verify_passes_on_a_seed_scene():
    result = luz.verify(source("scenes/seed/02-diffuse.json"), pixels=200, width=40, height=30)
    assert result["passed"], result["summary"]
    assert result["sampled"] == 200
    assert result["unexplained"] == 0


def test_verify_returns_the_report_the_cli_prints():
    scene = source("tests/scenes/spd/balls_s3.nff")
    args = ["--spd", "--width", "48", "--height", "48"]
    report = luz.verify(scene, pixels=300, worst=6, spd=True, width=48, height=48)
    cli = subprocess.run([LUZ, "verify", scene, *args, "--pixels", "300", "--worst", "6", "--quiet"],
                         capture_output=True, text=True)
    assert cli.returncode == (0 if report["passed"] else 3), cli.stderr
    lines = cli.stdout.splitlines()
    assert lines[-1] == ("PASS" if report["passed"] else "FAIL")
    x, y = report["worst_xy"]
    assert f"max abs error: {report['max_abs']:.3g} at ({x}, {y})" in lines
    listed = [line for line in lines if line.startswith("  (")]
    assert len(listed) == len(report["worst"]) == 6
    for line, pixel in zip(listed, report["worst"]):
        assert line.startswith(f"  ({pixel['x']}, {pixel['y']}) error {pixel['error']:.3g}: kernel "
                               + " ".join(f"{c:.5f}" for c in pixel["kernel"]))
        assert ("fragile: " + pixel["cause"] + ", " + pixel["detail"] in line) == pixel["fragile"]
        assert not pixel["unexplained"]
    errors = [p["error"] for p in report["worst"]]
    assert errors == sorted(errors, reverse=True)
    assert report["within_floors"] and report["over"] <= report["over_floor"]
    assert report["probe_pass"] and "the fragility probe alone: PASS" in cli.stdout
    assert f"({report['over']}, floor {100 * report['over_floor'] / 300:.2f}%" in cli.stdout


def test_info_is_what_the_cli_prints():
    scene = source("scenes/seed/08-glass-tir.json")
    i = luz.info(scene, samples=2)
    cli = subprocess.run([LUZ, "info", scene, "--samples", "2"], capture_output=True, text=True, check=True).stdout
    assert f"kernel build options: {i['build_options']}\n" in cli
    b = i["bvh"]
    assert f"bvh: {b['nodes']} nodes, {b['leaves']} leaves, depth {b['depth']}, " in cli
    for line in i["description"] + i["features"]:
        assert f"  {line}\n" in cli
    assert i["primitives"] > 0 and "-DLUZ_SAMPLING=" in i["build_options"]


def test_a_bad_scene_raises_luz_error_naming_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.nff"
    bad.write_text("v\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 16 16\ns 0 0 0 -1\n")
    with pytest.raises(luz.Error, match=r"bad\.nff:8: "):
        luz.render(str(bad))


def test_a_bad_setting_raises_naming_it():
    with pytest.raises(luz.Error, match=r"settings\.samples: must be 1 to 16"):
        luz.render(None, samples=0 - 3)
    with pytest.raises(TypeError, match="colour"):
        luz.render(None, colour=1)
