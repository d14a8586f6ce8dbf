#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Writes the seed corpus of a fuzz target into OUT (tests/fuzz/corpus/<target>/):

  make_corpus.py can  CAN_TOOL      OUT   frames the codec produced (`can_tool frames`)
  make_corpus.py cli                OUT   every program's command lines, valid and near-valid
  make_corpus.py world              OUT   WorldParams (fuzz_world.cpp's encoding), valid and not
  make_corpus.py json HILL_CROSSING OUT   real `hill_crossing --json` output and variants
"""
import json, math, os, struct, subprocess, sys, tempfile


def can_seeds(tool):
    frames = json.loads(subprocess.run([tool, "frames", "1", "6"], check=True, capture_output=True, text=True).stdout)["frames"]

    def rec(flags, ident, data):
        d = bytes.fromhex(data) if isinstance(data, str) else bytes(data)
        return bytes([flags, ident & 0xFF, ident >> 8, len(d)]) + d.ljust(8, b"\0")

    def ticks(skip=()):
        blob = b""
        for i, f in enumerate(frames):
            if i in skip:
                continue
            last = i + 1 == len(frames) or frames[i + 1]["id"] == 0x010  # the next tick's commands follow
            blob += rec(8 if last else 0, f["id"], f["data"])
        return blob

    # fuzz_can's flag 16 seals a frame (counter from its data, right CRC): fuzzed values still pass.
    sealed = b"".join(rec(16 | (8 if f["id"] == 0x161 else 0), f["id"], f["data"]) for f in frames[:40])
    return {
        "valid_ticks": ticks(),
        "lost_frames": ticks(skip=set(range(7, len(frames), 11))),
        "repeated_ticks": ticks() + ticks(),
        "sealed_frames": sealed,
        "error_frames": rec(4, 0x40, bytes(8)) + rec(4, 0x04, bytes([0, 0x20, 0, 0, 0, 0, 0, 0])) + rec(4, 0x100, bytes(8)),
        "malformed": rec(0, 0x1AB, b"\x11\x22") + rec(0, 0x100, b"\x01\x02") + rec(1, 0x100, bytes(4)) + rec(8, 0x161, bytes(8)),
    }


def cli_seeds():
    # fuzz_cli runs parse_cli in a scratch directory holding a.json, b.json and a directory d.
    lines = {
        "default_matrix": [],
        "one_scenario": ["--strategy", "basic", "--hill-slope", "30", "--hill-angle", "60", "--robots", "3",
                         "--trials", "5", "--seed", "7", "--time-limit", "300", "--noise", "0.5", "--jobs", "2"],
        "outputs_shard": ["--shard", "2/3", "--json", "out.json", "--csv", "out.csv", "--svg", "out.svg",
                          "--replay", "out.html"],
        "equals_form": ["--trials=3", "--strategy=coordination", "--hill-slope=10"],
        "merge": ["merge", "a.json", "b.json", "--json", "merged.json"],
        "print_fsm": ["--print-fsm", "coordination", "--format", "mermaid"],
        "help": ["--help"],
        "too_many_robots": ["--robots", "20"],
        "parallel_ridge": ["--hill-slope", "30", "--hill-angle", "90"],
        "output_is_directory": ["--json", "d"],
        "same_output_twice": ["--json", "out.json", "--csv", "./out.json"],
        "missing_value": ["--trials", "--seed", "3"],
        "unknown_option": ["--bogus", "1", "extra"],
        "merge_with_run_flag": ["--trials", "2", "merge", "a.json", "--json", "m.json"],
        # The other programs' parsers, after their "@program" word.
        "fault_sweep_soak": ["@fault_sweep", "--soak", "5", "--seed", "3", "--json", "fs.json", "--yes"],
        "fault_sweep_sweep": ["@fault_sweep", "--strategy", "basic", "--trials", "2", "--robots", "4"],
        "evolve": ["@evolve_self_assembly", "--generations", "2", "--population", "4", "--targets", "linear", "--output", "w.hpp"],
        "evolve_evaluate": ["@evolve_self_assembly", "--evaluate", "a.json", "--held-out", "3"],
        "firmware": ["@sbot_firmware", "--can", "vcan0", "--strategy", "basic", "--robot", "2", "--lockstep", "--ticks", "5"],
        "emulator": ["@sbot_board_emulator", "--can", "vcan0,vcan1", "--hill-slope", "30", "--hill-angle", "60",
                     "--seed", "4", "--lockstep", "--json", "e.json"],
        "monitor": ["@sbot_monitor", "--can", "lo", "--duration", "1.5"],
        "bench_controller": ["@bench_controller", "--strategy", "coordination", "--controller", "study", "--ticks", "9",
                             "--require-zero-allocations"],
        "bench_mock": ["@bench_mock", "--sizes", "3,30", "--robot-steps", "100", "--cpu", "0", "--print-hash"],
        "bench_mock_two_phase": ["@bench_mock", "--sensing", "previous_tick", "--threads", "1,2", "--min-part", "64", "--construction"],
        "bench_model_parameter": ["@bench_model_parameter", "--parameter", "gripper_jaw_speed", "--values", "10,0.7",
                                  "--jobs", "2"],
        "bench_can": ["@bench_can", "--ticks", "20000"],
        "bench_hsm": ["@bench_hsm", "--updates", "1000", "--repeat", "2", "--only", "hsm"],
    }
    return {name: b"\0".join(w.encode() for w in words) for name, words in lines.items()}


# fuzz_world's encoding: fields in read_params' order; per field a tag byte and its payload.
DEFAULT = b"\0"
def raw(x): return b"\x01" + struct.pack("<d", x)                       # any double
def special(i): return bytes([2, i])                                    # fuzz_world's table
def near(a, b): return bytes([3, a & 0xFF, b & 0xFF])                   # d * (1 + a/64) + b/128
def integer(v): return b"\x01" + struct.pack("<q", v)
def flag(v): return bytes([1 if v else 0])
FIELDS = ["arena_length", "arena_width", "start_zone.centre.x", "start_zone.centre.y", "start_zone.length",
          "start_zone.width", "light.x", "light.y", "target_zone_radius", "hill.slope_deg", "hill.angle_deg",
          "hill.height", "hill.plateau_width", "hill.position", "sbot.radius", "sbot.max_track_speed",
          "sbot.track_separation", "sbot.max_turret_rotation_speed", "sbot.stall_angle_deg", "sbot.com_height",
          "sbot.support_radius", "sbot.gripper_reach", "sbot.gripper_tolerance_deg", "sbot.grip_gap",
          "sbot.aperture_open", "sbot.aperture_closed", "sbot.aperture_gripped", "sbot.camera_range",
          "sbot.camera_self_occlusion", "sbot.proximity_half_angle_deg", "sim.substeps",
          "sim.collision_iterations", "sim.collision_tolerance", "faults.camera_miss_probability",
          "faults.proximity_noise", "faults.accelerometer_noise_deg", "faults.gripper_failure_probability",
          "faults.frozen_robot", "robots", "seed", "place_robots", "placement_clearance",
          "sbot.gripper_jaw_speed", "sbot.connected_drive_efficiency"]
BOOLS = {"sbot.camera_self_occlusion": False, "place_robots": True}
INTEGERS = {"sim.substeps", "sim.collision_iterations", "faults.frozen_robot", "robots", "seed"}


def world(robots=4, boards=False, steps=8, drive=(200, 200, 127, 0), **fields):
    """Every field default unless given (by its name with '.' as '__'), then the steps' commands."""
    fields = {k.replace("__", "."): v for k, v in fields.items()}
    fields.setdefault("robots", integer(robots))
    blob = b""
    for name in FIELDS:
        blob += fields.pop(name) if name in fields else (flag(BOOLS[name]) if name in BOOLS else DEFAULT)
    assert not fields, fields
    blob += flag(boards) + bytes([steps])
    left, right, turret, gripper = drive  # speeds as 127 + 100 * fraction of the maximum
    return blob + bytes([left, right, turret, gripper]) * (robots * steps)


def world_seeds():
    nan = special(0)
    return {
        "default_driving": world(),
        "boards_resolution": world(boards=True, steps=3, drive=(180, 60, 150, 1)),
        "hill_30_oblique": world(robots=3, hill__slope_deg=raw(30.0), hill__angle_deg=raw(60.0),
                                 hill__position=raw(1.4), light__x=raw(2.9)),
        "faults": world(faults__camera_miss_probability=raw(0.3), faults__accelerometer_noise_deg=raw(5.0),
                        faults__proximity_noise=raw(0.1), faults__gripper_failure_probability=raw(0.2),
                        faults__frozen_robot=integer(0)),
        "parked_gripping": world(robots=10, place_robots=flag(False), drive=(137, 137, 127, 2)),
        "small_robots_full_zone": world(robots=12, sbot__radius=raw(0.01), sbot__track_separation=raw(0.015),
                                        sbot__support_radius=raw(0.01), placement_clearance=raw(0.0),
                                        sim__substeps=integer(100)),
        "steep_toppling": world(robots=2, hill__slope_deg=raw(45.0), hill__position=raw(0.4), steps=8),
        "arena_nan": world(arena_length=nan),
        "robots_do_not_fit": world(robots=16),
        "big_world_not_built": world(robots=3000, arena_length=raw(40.0), arena_width=raw(30.0),
                                     start_zone__length=raw(20.0), start_zone__width=raw(25.0),
                                     start_zone__centre__x=raw(10.5), start_zone__centre__y=raw(15.0)),
        "light_on_start": world(light__x=raw(0.35)),
        "near_default": world(**{name.replace(".", "__"): near(-(i % 3), 0) for i, name in enumerate(FIELDS)
                                 if name not in BOOLS and name not in INTEGERS}),
    }


def json_seeds(hill_crossing):
    with tempfile.TemporaryDirectory() as tmp:
        def run(name, *args):
            path = os.path.join(tmp, name)
            subprocess.run([hill_crossing, *args, "--json", path], check=True, capture_output=True)
            with open(path, "rb") as fh:
                return fh.read()

        def compact(text):  # the same document, fewer bytes for the fuzzer to walk
            return json.dumps(json.loads(text), separators=(",", ":")).encode()

        small = ["--strategy", "basic", "--robots", "1", "--trials", "2", "--time-limit", "3", "--seed", "5"]
        s1 = compact(run("s1", *small, "--shard", "1/2"))
        s2 = compact(run("s2", *small, "--shard", "2/2"))
        other = compact(run("o", *small[:-1], "6", "--shard", "2/2"))
        all1 = compact(run("a1", "--strategy", "all", "--robots", "1", "--trials", "1", "--seed", "3", "--shard", "1/2"))
        all2 = compact(run("a2", "--strategy", "all", "--robots", "1", "--trials", "1", "--seed", "3", "--shard", "2/2"))
        hill = run("h", "--strategy", "basic", "--hill-slope", "10", "--robots", "2", "--trials", "2", "--seed", "9")

    def edit(doc, change):
        d = json.loads(doc)
        change(d)
        return json.dumps(d, separators=(",", ":")).encode()

    def bad_hash(d): d["trials"][0]["trajectory_hash"] = "0x" + "g" * 16
    def version_2(d): d["config"]["format_version"] = 2
    def big_run(d): d["config"]["trials_per_cell"] = 1000000; d["config"]["shard"] = {"k": 3, "n": 1000000}; d["trials"] = []
    def twice(d): d["config"]["strategies"] = ["basic", "basic"]
    def foreign(d): d["trials"][0]["seed"] = 99
    def float_count(d): d["trials"][0]["robots"] = 1.5
    return {
        "shards": s1 + b"\0" + s2,
        "all_strategies_shards": all2 + b"\0" + all1,
        "one_file_pretty": hill,
        "trial_twice": s1 + b"\0" + s1,
        "different_runs": s1 + b"\0" + other,
        "three_files": s1 + b"\0" + s2 + b"\0" + s1,
        "bad_hash": edit(s1, bad_hash) + b"\0" + s2,
        "format_version_2": edit(s1, version_2),
        "big_run_empty_shard": edit(s1, big_run),
        "strategy_twice": edit(s1, twice),
        "foreign_trial": edit(s2, foreign),
        "float_count": edit(s1, float_count),
        "not_json": b"{\"config\": " + b"\0" + s2,
    }


def main():
    target = sys.argv[1]
    if target == "can":
        seeds, out = can_seeds(sys.argv[2]), sys.argv[3]
    elif target == "cli":
        seeds, out = cli_seeds(), sys.argv[2]
    elif target == "world":
        seeds, out = world_seeds(), sys.argv[2]
    elif target == "json":
        seeds, out = json_seeds(sys.argv[2]), sys.argv[3]
    else:
        sys.exit(__doc__)
    os.makedirs(out, exist_ok=True)
    for name, blob in seeds.items():
        with open(os.path.join(out, name), "wb") as fh:
            fh.write(blob)


if __name__ == "__main__":
    main()
