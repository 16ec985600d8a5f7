#!/usr/bin/env python3
"""Writes the fuzzer's seed corpus (tests/fuzz/corpus/seed-*).

Each seed is a small program in the fuzzer's input format (see fuzz.h): op
bytes, each followed by the operand bytes its generator reads. Op indices come
from the fuzzer itself (FIXEDGL_FUZZ_LIST_OPS=1), so seeds are written by op
name. The operand layouts below follow the generators in fuzz_*.cpp; a layout
that drifts only makes a seed less pointed, never invalid (every byte string
is a valid input).

    tests/fuzz/make_corpus.py build-fuzz/tests/fuzz/fixedgl_fuzzer
"""
import os
import random
import struct
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def op_table(fuzzer):
    env = dict(os.environ, FIXEDGL_FUZZ_LIST_OPS="1")
    out = subprocess.run([fuzzer], env=env, capture_output=True, text=True, check=True).stdout
    return {name: int(index) for index, name in (line.split(" ", 1) for line in out.splitlines())}


class Program:
    """Builds one input. Indices into the generators' tables are noted."""

    def __init__(self, ops, fmt=0, depth=2, stencil=1, w=5, h=5):
        self.ops = ops
        # arena seed; CreateContext(slot 0, format, depth, stencil, no accum);
        # MakeCurrent(slot 0, w, h, no pitch padding, the right type).
        # Formats: 0 RGBA 1 BGRA 2 ARGB 3 RGB 4 RGB_565. Depth: 0 none,
        # 1 16, 2 24. Stencil: 0 none, 1 8. Sizes: 0 1, 5 16, 9 64, 11 128.
        self.b = bytearray([1, 2, 3, 4, 0, fmt, depth, stencil, 1, 0, w, h, 1, 1])

    def raw(self, *data):
        self.b += bytes(data)
        return self

    def op(self, name, *operands):
        # One byte, or 255 and the rest for ops past 254 (gl_fuzzer.cpp read_op_index).
        index = self.ops[name]
        code = (index,) if index < 255 else (255, index - 255)
        return self.raw(*code, *operands)

    @staticmethod
    def f(x):  # a scene value: Input::any_float's int16 / 8192 branch
        v = max(-32768, min(32767, int(round(x * 8192))))
        return (0x80,) + tuple(struct.pack("<h", v))

    @staticmethod
    def u16(v):
        return tuple(struct.pack("<H", v & 0xFFFF))

    def begin(self, mode=4):
        return self.op("Begin", 1, mode)

    def vertices(self, points):
        self.op("Vertices", len(points))
        for p in points:
            if p == "nan":  # glVertex4f(NaN, inf, FLT_MAX, -inf): special floats 4, 5, 7, 6
                self.raw(3, 4, 5, 7, 6)
            else:
                self.raw(7, *self.f(p[0]), *self.f(p[1]), *self.f(p[2]))
        return self

    def triangle(self, mode=4):
        return self.begin(mode).vertices([(-0.9, -0.9, 0), (0.9, -0.8, 0.2), (0.1, 0.9, -0.3)]).op("End")

    def new_list(self, name, execute=False):
        return self.op("NewList", 1, name - 1, 1, 1 if execute else 0)

    def call_list(self, name):
        return self.op("CallList", 1, name - 1)

    def make_current(self, slot, w, h):
        return self.op("MakeCurrent", slot, w, h, 1, 1)

    def array(self, which, size, type_index, stride_index, offset, enable=True):
        # which: 0 vertex 1 normal 2 colour 3 texcoord 4 edge flag 5 index;
        # types: 0 BYTE 1 UBYTE 2 SHORT 3 USHORT 4 INT 5 UINT 6 FLOAT 7 DOUBLE
        # 9 bogus; strides: 0 0, 3 1, 5 3, 7 8, 9 16, 13 255, 14 -1, 15 4096.
        return self.op("ArrayPointer", which, size + 1, type_index, stride_index, offset, 0 if enable else 1)

    def draw_arrays(self, mode, first, count):
        return self.op("DrawArrays", 1, mode, 1, *self.u16(first), *self.u16(count))

    def finish(self):
        return self.op("Finish/Flush", 0)


def seeds(ops):
    P = lambda **kw: Program(ops, **kw)
    s = {}
    s["triangle"] = P().triangle().finish()
    for fmt, name in [(1, "bgra"), (2, "argb"), (3, "rgb"), (4, "rgb565")]:
        s["triangle-" + name] = P(fmt=fmt).triangle(mode=9).finish()
    s["no-depth-buffer"] = P(depth=0, stencil=0).triangle().finish()
    s["resize"] = (P().triangle().finish().make_current(0, 0, 0).triangle().finish()
                   .make_current(0, 11, 2).triangle().finish())
    s["one-by-one"] = P(w=0, h=0).triangle().finish().op("OSMesaGetBuffers")
    s["end-without-begin"] = P().op("End").op("End").triangle()
    s["begin-inside-begin"] = P().begin().begin().vertices([(0, 0, 0)]).op("End").op("End")
    s["begin-bad-mode"] = P().op("Begin", 0, 0).op("End").op("Begin", 0, 1, 0x34, 0x12, 0, 0).op("End")
    s["commands-inside-begin-end"] = (P().begin().op("LoadIdentity").op("MatrixMode", 1, 1)
                                      .op("PushMatrix").op("GetError").op("Clear", 0, 0, 0, 0, 0)
                                      .op("NewList", 1, 0, 1, 0).op("EndList").op("End"))
    s["newlist-inside-newlist"] = (P().new_list(1).new_list(2).triangle().op("EndList")
                                   .op("EndList").call_list(1))
    s["list-calls-itself"] = P().new_list(1, True).call_list(1).triangle().op("EndList").call_list(1).call_list(1)
    s["list-chain"] = (P().new_list(1).call_list(2).op("EndList").new_list(2).call_list(3).triangle()
                       .op("EndList").new_list(3).call_list(1).op("EndList").call_list(1))
    s["list-of-primitives"] = (P().new_list(1).triangle().triangle(mode=5).triangle(mode=9)
                               .op("EndList").call_list(1).call_list(1).finish())
    s["list-begin-without-end"] = (P().new_list(1).begin().vertices([(0, 0, 0), (1, 0, 0)])
                                   .op("EndList").call_list(1).vertices([(0, 1, 0)]).op("End").finish())
    s["list-command-splits-primitive"] = (P().new_list(2).op("EndList").new_list(1).begin()
                                          .vertices([(-1, -1, 0), (0, -1, 0), (-1, 0, 0)]).call_list(2)
                                          .vertices([(0, 0, 0), (1, 0, 0), (0, 1, 0)]).op("End")
                                          .op("EndList").call_list(1).finish())
    p = P().op("GenLists", 3).new_list(1).triangle().op("EndList")
    for type_index in range(12):  # every glCallLists name type, then bogus ones
        p.op("CallLists", type_index, 16, 3, 0, 1, 1, 0, 1, 1, 1, 0, 1, 1, 0, 0)
    s["call-lists-types"] = p.op("DeleteLists", 1, 0, 4).op("ListBase", 1, 2).call_list(1)
    p = P()
    for mode in range(3):  # modelview, projection, texture: overflow then underflow
        p.op("MatrixMode", 1, mode)
        p.raw(*[ops["PushMatrix"]] * 34).raw(*[ops["PopMatrix"]] * 36)
    s["matrix-stacks-overflow"] = p.triangle()
    s["attrib-stacks-overflow"] = (P().raw(*[ops["PushAttrib"], 0, 0] * 17).raw(*[ops["PopAttrib"]] * 18)
                                   .raw(*[ops["PushClientAttrib"], 0] * 17).raw(*[ops["PopClientAttrib"]] * 18)
                                   .triangle())
    s["arrays-basic"] = P().array(0, 3, 6, 0, 0).array(2, 4, 1, 0, 0).draw_arrays(4, 0, 30).finish()
    s["arrays-bogus-strides"] = (P().array(0, 2, 2, 13, 3).array(2, 4, 1, 5, 1).array(1, 3, 0, 15, 7)
                                 .draw_arrays(5, 0, 60).array(0, 4, 7, 14, 0).array(0, 5, 9, 3, 0)
                                 .draw_arrays(6, 3, 500).finish())
    s["draw-elements"] = (P().array(0, 3, 6, 0, 0).op("DrawElements", 1, 4, 1, 1, 12, 0,
                                                       *sum((Program.u16(i) for i in range(12)), ()), 0, 0, 1)
                          .op("DrawElements", 1, 4, 5, 1, 3, 0, 0, 0, 1, 0, 2, 0, 1).finish())
    p = P()
    for fmt in range(16):  # every glInterleavedArrays format, then bogus ones, each drawn
        p.op("InterleavedArrays", fmt, fmt % 16, fmt * 3).draw_arrays(4, 0, 24)
    s["interleaved-arrays"] = p.finish()
    s["array-element-inside-begin-end"] = (P().array(0, 3, 6, 0, 0).array(1, 3, 6, 9, 0).begin()
                                           .raw(*[ops["ArrayElement"], 1, 5, 0] * 9).op("End").finish())
    s["multi-draws"] = (P().array(0, 4, 6, 0, 0).op("MultiDrawArrays", 1, 4, 3, 1, 0, 0, 9, 0, 1, 3, 0, 6, 0)
                        .op("MultiDrawElements", 1, 4, 2, 3, 1, 3, 0, 0, 0, 1, 0, 2, 0, 1, 0, 0, 1, 1, 1))
    s["error-per-context"] = (P().op("CreateContext", 1, 0, 2, 1, 1).make_current(1, 5, 5).triangle()
                              .op("ErrorThenSwitch").make_current(0, 5, 5).op("ErrorThenSwitch")
                              .make_current(1, 5, 5).triangle().op("DestroyContext", 1).triangle())
    s["destroy-current"] = P().op("DestroyContext", 0).triangle().make_current(0, 5, 5)
    s["nan-vertices"] = P().begin(4).vertices(["nan", (0, 0, 0), "nan", (1, 1, 0), (0, 1, 0), "nan"]).op("End").finish()
    s["viewport-extremes"] = (P().op("Viewport/Scissor", 5, 5, 5, 5, 0).triangle()
                              .op("Viewport/Scissor", 6, 6, 7, 7, 0).triangle()
                              .op("Viewport/Scissor", 3, 3, 4, 4, 1).triangle().finish())
    s["row-length-y-up"] = (P().op("OSMesaPixelStore", 1, 0, 2).op("OSMesaPixelStore", 0, 0).triangle()
                            .finish().op("OSMesaPixelStore", 1, 3, 3).finish())
    s["read-pixels"] = (P().triangle().op("ReadPixels", 0, 0, 8, 8, 18, 18).op("ReadPixels", 7, 6, 0, 0, 70, 3)
                        .op("ReadPixels", 8, 8, 4, 4, 1, 1).op("ReadPixels", 10, 10, 9, 9, 0, 30))
    # DrawPixels(format, type, w + 2, h + 2, no image when 0): RGBA bytes, depth
    # floats, a stencil bitmap, depth-stencil 24_8, a null image; then in a list.
    s["draw-pixels"] = (P().triangle().op("DrawPixels", 0, 0, 12, 10, 1).op("DrawPixels", 8, 6, 9, 9, 1)
                        .op("DrawPixels", 9, 8, 20, 6, 1).op("DrawPixels", 10, 13, 6, 6, 1)
                        .op("DrawPixels", 0, 0, 5, 5, 0).new_list(1).op("DrawPixels", 1, 9, 8, 8, 1)
                        .op("EndList").call_list(1).finish())
    # TextureUnit(unit, which): glActiveTexture or glClientActiveTexture, 8 and
    # 9 past the last unit; texcoord arrays on units 0, 1 and 3, then drawn.
    s["multitexture-arrays"] = (P().array(0, 3, 6, 0, 0).array(3, 2, 6, 0, 8).op("TextureUnit", 1, 0)
                                .op("TextureUnit", 1, 1).array(3, 4, 2, 7, 4).op("TextureUnit", 3, 1)
                                .array(3, 1, 7, 0, 2).op("TextureUnit", 9, 0).op("TextureUnit", 8, 1)
                                .draw_arrays(4, 0, 30).op("TextureUnit", 7, 0).triangle().finish())
    s["clears"] = P().op("Clear", 0, 0xff, 0x47, 0, 0).op("Clear", 1, 0).triangle().finish()
    rng = random.Random(7)
    for i in range(4):  # unstructured: whatever the bytes say
        s["random-%d" % i] = P().raw(*[rng.randrange(256) for _ in range(120)])
    return s


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    ops = op_table(sys.argv[1])
    out = os.path.join(HERE, "corpus")
    os.makedirs(out, exist_ok=True)
    for name, program in sorted(seeds(ops).items()):
        with open(os.path.join(out, "seed-" + name), "wb") as f:
            f.write(program.b)
    print("wrote %d seeds to %s" % (len(seeds(ops)), out))


if __name__ == "__main__":
    main()
