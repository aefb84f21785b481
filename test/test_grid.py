"""GridMap, map files and the seeded map families (and that regions follow the grid axes)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from skypilot.grid import (
    DENSITIES,
    FAMILIES,
    GridError,
    GridMap,
    check_start,
    generate_map,
    load_map,
    save_map,
)

L_MAP = """
...
.#.
##.
"""


def test_text_is_top_row_first_and_cells_are_x_east_y_north():
    g = GridMap.from_text(L_MAP)
    assert (g.width, g.height) == (3, 3)
    # bottom text row "##." is y = 0
    assert not g.is_free((0, 0)) and not g.is_free((1, 0)) and g.is_free((2, 0))
    assert not g.is_free((1, 1))
    assert g.obstacles[0, 0] and g.obstacles[1, 1] and not g.obstacles[2, 1]
    assert g.free_count == 6
    assert g.to_text() == L_MAP.strip()


def test_neighbours_are_free_in_bounds_in_order_n_e_s_w():
    g = GridMap.from_text(".....\n.....\n.....")
    assert g.neighbours((2, 1)) == [(2, 2), (3, 1), (2, 0), (1, 1)]
    assert g.neighbours((0, 0)) == [(0, 1), (1, 0)]
    g2 = GridMap.from_text(L_MAP)
    assert g2.neighbours((2, 1)) == [(2, 2), (2, 0)]  # west (1, 1) is an obstacle


def test_metres_round_trip_with_origin_and_resolution():
    g = GridMap(np.zeros((4, 5), dtype=bool), resolution=2.0, origin=(10.0, -4.0))
    assert g.cell_center((0, 0)) == (11.0, -3.0)
    assert g.cell_center((4, 3)) == (19.0, 3.0)
    for c in [(0, 0), (4, 3), (2, 1)]:
        assert g.cell_at(*g.cell_center(c)) == c
    assert g.cell_at(10.0, -4.0) == (0, 0)  # the south-west corner belongs to cell (0, 0)
    with pytest.raises(GridError, match="outside"):
        g.cell_at(9.9, 0.0)
    assert g.cell_at(100.0, 100.0, clamp=True) == (4, 3)


@pytest.mark.parametrize(
    "text, match",
    [("..\n...", "non-rectangular grid: row 1"), ("", "empty map"), ("..\n.x", "unknown map character")],
)
def test_bad_text_maps_say_what_is_wrong(text, match):
    with pytest.raises(GridError, match=match):
        GridMap.from_text(text)


def test_bad_arrays_and_starts():
    with pytest.raises(GridError, match="empty map"):
        GridMap(np.zeros((0, 3), dtype=bool))
    with pytest.raises(GridError, match="non-rectangular"):
        GridMap(np.zeros(5, dtype=bool))
    with pytest.raises(GridError, match="resolution"):
        GridMap(np.zeros((2, 2), dtype=bool), resolution=0.0)
    g = GridMap.from_text(L_MAP)
    with pytest.raises(GridError, match=r"start \(0, 0\) is on an obstacle"):
        check_start(g, (0, 0))
    with pytest.raises(GridError, match=r"start \(3, 0\) is outside the 3 x 3 map"):
        check_start(g, (3, 0))
    assert check_start(g, (np.int64(2), 0)) == (2, 0)


def test_maps_are_immutable_and_compare_by_content():
    g = GridMap.from_text(L_MAP)
    with pytest.raises(ValueError):
        g.obstacles[0, 2] = True
    assert g == GridMap.from_text(L_MAP)
    assert hash(g) == hash(GridMap.from_text(L_MAP))
    assert g != GridMap.from_text(L_MAP, resolution=1.0)


def test_regions_follow_the_grid_conventions():
    # Regions live in skypilot.regions; here: they agree with the grid's axes (y north from the
    # south edge, quadrant I top-right).
    from skypilot import regions

    q1 = regions.quadrant(1, 10, 10).cells
    assert len(q1) == 25 and (9, 9) in q1 and (5, 5) in q1 and (4, 5) not in q1
    assert (0, 9) in regions.quadrant(2, 10, 10).cells and (0, 0) in regions.quadrant(3, 10, 10).cells
    assert (9, 0) in regions.quadrant(4, 10, 10).cells
    assert regions.half("north", 10, 10).cells == q1 | regions.quadrant(2, 10, 10).cells
    assert regions.rows(0, 0, 10, 10).cells == frozenset((x, 0) for x in range(10))


def test_sample_field_loads_as_documented(sample_map):
    g = load_map(sample_map)
    assert (g.width, g.height, g.resolution, g.origin) == (10, 10, 2.0, (0.0, 0.0))
    assert g.free_count == 86 and g.is_connected()
    assert not g.is_free((2, 7)) and not g.is_free((1, 1)) and g.is_free((0, 0))


def test_map_server_yaml_and_json_round_trip(tmp_path):
    g = generate_map("blocks", "medium", 7, 5, seed=3, resolution=0.5)
    g = GridMap(g.obstacles, resolution=0.5, origin=(-3.0, 2.5))
    assert load_map(save_map(g, tmp_path / "m.yaml")) == g
    assert (tmp_path / "m.pgm").exists()
    assert load_map(save_map(g, tmp_path / "m.json")) == g
    doc = json.loads((tmp_path / "m.json").read_text())
    assert doc["rows"][0] == g.to_text().splitlines()[0]  # top row first


def test_map_server_thresholds_negate_and_unknown(tmp_path):
    # 3 x 1 image: black (occupied), grey 205 (unknown, p = 0.196), white (free)
    (tmp_path / "m.pgm").write_bytes(b"P5\n3 1\n255\n" + bytes([0, 205, 254]))
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 1.0\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    g = load_map(tmp_path / "m.yaml")
    assert [g.is_free((x, 0)) for x in range(3)] == [False, False, True]  # unknown is not flown
    (tmp_path / "n.yaml").write_text("image: m.pgm\nresolution: 1.0\norigin: [0, 0, 0]\nnegate: 1\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    assert [load_map(tmp_path / "n.yaml").is_free((x, 0)) for x in range(3)] == [True, False, False]
    (tmp_path / "r.yaml").write_text("image: m.pgm\nresolution: 1.0\norigin: [0, 0, 0.5]\n")
    with pytest.raises(GridError, match="rotated"):
        load_map(tmp_path / "r.yaml")
    with pytest.raises(FileNotFoundError):
        load_map(tmp_path / "missing.yaml")


@pytest.mark.parametrize("family", FAMILIES)
@pytest.mark.parametrize("density", list(DENSITIES))
def test_families_hit_the_documented_density_and_stay_connected(family, density):
    for seed in range(5):
        g = generate_map(family, density, 10, 10, seed=seed)
        assert 100 - g.free_count == round(DENSITIES[density] * 100)
        assert g.is_connected()  # every free cell reachable: CR over free = over reachable


def test_generators_are_seeded_and_differ_by_seed():
    a = generate_map("blocks", "dense", seed=11)
    assert a == generate_map("blocks", "dense", seed=11)
    assert a != generate_map("blocks", "dense", seed=12)
    assert generate_map("scattered", "dense", 32, 24, seed=1).is_connected()
    with pytest.raises(GridError, match="unknown map family"):
        generate_map("caves", "dense")
    with pytest.raises(GridError, match="unknown density"):
        generate_map("blocks", "extreme")


def test_blocks_family_has_multi_cell_obstacles():
    g = generate_map("blocks", "dense", seed=0)
    # some obstacle touches another obstacle (rectangles / L shapes, not single cells)
    obs = g.obstacles
    touching = (obs[1:, :] & obs[:-1, :]).any() or (obs[:, 1:] & obs[:, :-1]).any()
    assert touching
