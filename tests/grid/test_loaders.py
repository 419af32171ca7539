"""Loaders and writers for every supported format, and one clear sentence for every broken file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from llmastar.errors import MapFormatError
from llmastar.grid.core import Grid
from llmastar.grid.image import load_image, write_image
from llmastar.grid.load import load_map
from llmastar.grid.movingai import load_movingai, load_scen, write_movingai
from llmastar.grid.ros import load_ros
from llmastar.grid.text import load_text, write_text

SAMPLE = np.array([[True, False, True], [True, True, False]])


def test_text_round_trip(tmp_path):
    path = tmp_path / "m.txt"
    write_text(Grid(SAMPLE), path)
    assert path.read_text() == ".#.\n..#\n"
    assert np.array_equal(load_text(path).free, SAMPLE)


def test_movingai_round_trip_and_terrain(tmp_path):
    path = tmp_path / "m.map"
    write_movingai(Grid(SAMPLE), path)
    assert np.array_equal(load_movingai(path).free, SAMPLE)
    path.write_text("type octile\nheight 2\nwidth 4\nmap\n.GS@\nOTW.\n")
    assert load_movingai(path).free.tolist() == [[True, True, True, False], [False, False, False, True]]


def test_movingai_shared_map_dimensions(movingai_dir):
    grid = load_movingai(movingai_dir / "arena.map")
    assert grid.shape == (49, 49)
    assert grid.free_count() == 2054


def test_scen_converts_x_y_to_row_column(tmp_path):
    path = tmp_path / "m.scen"
    path.write_text("version 1\n0\tm.map\t4\t2\t3\t1\t0\t0\t3.41421\n")
    (scenario,) = load_scen(path)
    assert scenario.start == (1, 3) and scenario.goal == (0, 0)
    assert scenario.width == 4 and scenario.height == 2 and scenario.optimal_length == pytest.approx(3.41421)


def _write_pgm(path: Path, values: np.ndarray) -> None:
    Image.fromarray(values.astype(np.uint8), mode="L").save(path)


def test_ros_map_thresholds_negate_and_unknown(tmp_path):
    # 254 = free, 0 = occupied, 205 = unknown (map_server's trinary convention).
    _write_pgm(tmp_path / "m.pgm", np.array([[254, 0, 205]]))
    yaml_text = "image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: {neg}\n" \
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    (tmp_path / "m.yaml").write_text(yaml_text.format(neg=0))
    assert load_ros(tmp_path / "m.yaml").free.tolist() == [[True, False, False]]
    assert load_ros(tmp_path / "m.yaml", unknown_is_free=True).free.tolist() == [[True, False, True]]
    (tmp_path / "m.yaml").write_text(yaml_text.format(neg=1))
    assert load_ros(tmp_path / "m.yaml").free.tolist() == [[False, True, False]]
    (tmp_path / "m.yaml").write_text(yaml_text.format(neg=0).replace("resolution: 0.05", "resolution: 0"))
    with pytest.raises(MapFormatError, match="'resolution' must be positive"):  # poses would divide by it
        load_ros(tmp_path / "m.yaml")


def test_image_threshold(tmp_path):
    path = tmp_path / "m.png"
    write_image(Grid(SAMPLE), path)
    assert np.array_equal(load_image(path).free, SAMPLE)
    _write_pgm(tmp_path / "gray.png", np.array([[100, 200]]))
    assert load_image(tmp_path / "gray.png", threshold=150).free.tolist() == [[False, True]]
    assert load_map(str(tmp_path / "gray.png"), image_threshold=50).grid.free.tolist() == [[True, True]]


def test_load_map_dispatches_by_suffix_and_knows_builtins(tmp_path):
    spec = load_map("Canyon-24")
    assert spec.start == (2, 17) and spec.goal == (15, 2)
    write_text(Grid(SAMPLE), tmp_path / "m.txt")
    assert load_map(str(tmp_path / "m.txt")).start is None


BROKEN: dict[str, tuple[str, bytes | str, str]] = {
    "ragged text": ("m.txt", "...\n..\n", "ragged"),
    "unknown text char": ("m.txt", "..x\n...\n", "unknown character 'x'"),
    "empty text": ("m.txt", "\n\n", "no map rows"),
    "binary text": ("m.txt", b"\x89PNG\x00\xff", "not a text map"),
    "wrong header": ("m.map", "type octile\nheigth 2\nwidth 2\nmap\n..\n..\n", "should be 'height"),
    "bad number": ("m.map", "type octile\nheight two\nwidth 2\nmap\n..\n..\n", "not a whole number"),
    "too few rows": ("m.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n", "says 3 rows"),
    "too many rows": ("m.map", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "says 1 rows"),
    "ragged map": ("m.map", "type octile\nheight 2\nwidth 2\nmap\n..\n.\n", "has 1 characters"),
    "unknown terrain": ("m.map", "type octile\nheight 1\nwidth 2\nmap\n.X\n", "unknown terrain 'X'"),
    "absurd size": ("m.map", "type octile\nheight 999999999\nwidth 999999999\nmap\n", "larger than the limit"),
    "zero size": ("m.map", "type octile\nheight 0\nwidth 5\nmap\n", "no cells"),
    "missing image": ("m.yaml", "image: nothere.pgm\nresolution: 0.05\n", "does not exist"),
    "yaml not a mapping": ("m.yaml", "- just\n- a list\n", "YAML mapping"),
    "bad yaml": ("m.yaml", "image: [unclosed\n", "not valid YAML"),
    "bad thresholds": ("m.yaml", "image: m.pgm\nfree_thresh: 0.9\noccupied_thresh: 0.1\n", "thresholds"),
    "raw mode": ("m.yaml", "image: m.pgm\nmode: raw\n", "not supported"),
    "not an image": ("m.png", "this is text", "not a readable image"),
    "unknown suffix": ("m.xyz", "...", "unknown map format"),
    "bad scen": ("m.scen", "version 1\n0\tm.map\t4\n", "fields, not 9"),
    "scen header": ("m.scen", "hello\n", "must start with 'version 1'"),
}


@pytest.mark.parametrize("case", list(BROKEN))
def test_broken_files_raise_one_sentence_naming_the_file(tmp_path, case):
    name, content, expected = BROKEN[case]
    path = tmp_path / name
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    with pytest.raises(MapFormatError) as error:
        load_scen(path) if name.endswith(".scen") else load_map(str(path))
    message = str(error.value)
    assert str(path) in message
    assert expected in message
    assert "\n" not in message


def test_missing_file_and_misspelt_builtin():
    with pytest.raises(MapFormatError, match="did you mean 'aisle-24'"):
        load_map("aisle-23")
    with pytest.raises(MapFormatError, match="no such file"):
        load_text(Path("/nonexistent/map.txt"))


def test_grid_is_immutable():
    grid = Grid(SAMPLE)
    with pytest.raises(ValueError):
        grid.free[0, 0] = False
