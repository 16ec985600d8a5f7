#!/usr/bin/env python3
"""Where FixedGL's time goes in one bench scene, by pipeline stage.

Reads `perf report --stdio --no-children --sort symbol` output restricted to
libfixedgl (stdin) and prints each stage's share of FixedGL's samples. The
stage of a function is decided by the first pattern below found in its
name; the table is the one place that maps FixedGL's functions to stages.

    perf record -o P fixedgl_bench --filter SCENE ...
    perf report -i P --stdio --no-children --sort symbol --dsos libfixedgl.so.0.1.0 \\
        | bench/stages.py SCENE
"""
import re
import sys

# (stage, regular expressions searched in function names), checked in order.
STAGES = [
    ("submit", ["::api::", "::lists::", "^gl[A-Z]", "fetch_array", "element",
                "tnl::fix_up", "tnl::vertex_stored",
                "tnl::begin_primitive", "tnl::end_primitive", "current_context"]),
    ("lighting", ["light_", "MaterialCache", "normalize", "transformed_normal",
                  "setup_lighting"]),
    ("transform", ["run_vertex_stage", "transform_point", "clipmask", "viewport_map",
                   "fog_coordinate", "ClipVertex"]),
    ("assembly+clip", ["for_each_", "draw_triangle_segment", "TriangleStages", "clip_",
                       "draw_batch", "draw_triangles", "draw_lines", "draw_points",
                       "wrap_buffers", "draw_pending"]),
    ("setup", ["prepare_triangle", "setup_triangle", "tiny_box", "setup_planes", "plane_basis",
               "make_plane", "TriangleBin", "draw_triangle", "draw_line", "draw_point",
               "fill_kernel", "fill_primitive", "DepthBounds", "max_depth_",
               "lowest_fragment_depth"]),
    ("raster", ["fill_", "row_span", "simd::", "simd16::", "run_parallel", "WorkerPool"]),
    ("clear+present", ["clear", "present", "copy_depth", "readback", "read_pixels"]),
]


def stage_of(symbol):
    for stage, patterns in STAGES:
        if any(re.search(p, symbol) for p in patterns):
            return stage
    return "other"


def main():
    scene = sys.argv[1] if len(sys.argv) > 1 else "scene"
    shares = {stage: 0.0 for stage, _ in STAGES}
    shares["other"] = 0.0
    for line in sys.stdin:
        m = re.match(r"\s*([0-9.]+)%\s+\[\.\]\s+(.*?)\s*$", line)
        if m:
            shares[stage_of(m.group(2))] += float(m.group(1))
    total = sum(shares.values())
    if total == 0:
        print(f"{scene:<26} no FixedGL samples")
        return
    cells = "  ".join(f"{stage} {100 * v / total:4.1f}%" for stage, v in shares.items())
    print(f"{scene:<26} {cells}")


if __name__ == "__main__":
    main()
