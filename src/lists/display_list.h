// Display lists. A list is a sequence of commands: state commands are kept
// as closures that re-issue the GL call, and runs of glBegin/glEnd become
// vertex nodes drawn as Mesa's vbo_save draws them (vbo_save_api.c
// compile_vertex_list): consecutive primitives of one mode merged, triangle
// strips joined by degenerate triangles, and drawn as indexed draws.
#pragma once

#include <GL/gl.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <variant>
#include <vector>

#include "state/context.h"

namespace fgl::lists {

// The attributes a compiled glBegin/glEnd keeps per vertex, in the order
// Mesa's loopback replays them (vbo_save_loopback.c: VERT_ATTRIB order).
// Each is kept as four floats; the table in display_list.cpp says how it is
// given, replayed and made current.
// Unit u's texture coordinate is kListTexCoord + u.
enum ListAttrib { kListNormal, kListColor, kListSecondaryColor, kListFogCoord, kListTexCoord,
                  kListEdgeFlag = kListTexCoord + kMaxTextureUnits, kListAttribCount };
constexpr ListAttrib texcoord_list_attrib(int unit) { return ListAttrib(kListTexCoord + unit); }

// glBegin/glEnd vertices compiled into a list. Attributes the list did not
// set before a vertex are taken from the current state when the list runs.
struct VertexNode {
  struct Prim {
    GLenum mode;
    size_t start, count;
  };
  // One attribute over the node's vertices: its value at each and whether
  // the list gave it there. Empty while no vertex of the node has it.
  struct Attrib {
    std::vector<Vec4> value;
    std::vector<uint8_t> set;
    int size = 0;  // the most components it was given with (the format's size)
    bool set_at(size_t i) const { return i < set.size() && set[i]; }
  };
  std::vector<Vec4> position;
  std::array<Attrib, kListAttribCount> attribs;
  std::vector<Prim> prims;
  // glMaterial between glBegin and glEnd: per-vertex material, as Mesa's
  // vbo_save keeps it (a vertex attribute, not a command splitting the
  // node); each change applies from vertex `vertex` on.
  struct MaterialChange {
    size_t vertex;
    GLenum face, pname;
    std::array<GLfloat, 4> params;
  };
  std::vector<MaterialChange> materials;
  // The node's last primitive is left open: a glCallList came between its
  // glBegin and glEnd. Replayed as Mesa's loopback does, through glBegin
  // and the vertex commands, so the called list's vertices and a later
  // glEnd continue it.
  bool loopback = false;
  // The attribute values at the node's end, which become current after it
  // (bit i of final_set for ListAttrib i).
  uint32_t final_set = 0;
  std::array<Vec4, kListAttribCount> final_value{};
  // Some vertex takes the attribute from the list: it is part of the
  // node's vertex format, so per vertex in its draws.
  bool varying(ListAttrib a) const { return !attribs[size_t(a)].value.empty(); }
};

using Closure = std::function<void()>;
using Command = std::variant<Closure, VertexNode>;

struct DisplayList {
  std::vector<Command> commands;
};

// The list being compiled, with the attribute values it has set so far.
struct Compiler {
  GLuint name = 0;
  GLenum mode = 0;
  std::unique_ptr<DisplayList> list;
  std::unique_ptr<VertexNode> node;  // the open vertex node, if any
  bool inside_begin_end = false;
  GLenum begin_mode = 0;  // of the compiled glBegin in progress
  // The attribute values the list has given (ListAttrib order; bit i of
  // attrib_set for attribute i) and their sizes.
  uint32_t attrib_set = 0;
  std::array<Vec4, kListAttribCount> attrib{};
  std::array<int, kListAttribCount> attrib_size{};
  // A colour or normal was given since the list last made its attributes
  // current (at a vertex node's end): a state command recorded now must see
  // them current, as Mesa's ATTR opcodes are.
  bool attribs_pending = false;
};

// The context's own list state; the lists themselves belong to its share
// group (Context::shared).
struct ListState {
  std::unique_ptr<Compiler> compiler;
  GLuint base = 0;
  int call_depth = 0;  // nesting of glCallList while executing
};

// Mesa's MAX_LIST_NESTING.
constexpr int kMaxListNesting = 64;

// True while commands are being recorded (and not replayed from a list).
bool compiling(const Context& ctx);
// True between a glBegin and its glEnd of the list being compiled.
bool inside_compiled_begin_end(const Context& ctx);
// Records a closure; returns true when the command must not also execute
// now (GL_COMPILE). Between a compiled glBegin and glEnd the command is
// illegal: the list gets GL_INVALID_OPERATION in its place (Mesa's
// _mesa_compile_error), raised now too under GL_COMPILE_AND_EXECUTE.
bool record(Context& ctx, Closure closure);
// The same for the commands legal between glBegin and glEnd (glCallList,
// glMaterial): recorded wherever they come.
bool record_anywhere(Context& ctx, Closure closure);
// glCallList/glCallLists: recorded anywhere; between a compiled glBegin and
// glEnd they leave the primitive's state unknown, so a following glEnd is
// compiled as the command itself (Mesa's PRIM_UNKNOWN after save_CallList).
bool record_call(Context& ctx, Closure closure);
// An error compiled into the list: raised each time the list runs, and now
// under GL_COMPILE_AND_EXECUTE.
void compile_error(Context& ctx, GLenum error);

// An attribute command FixedGL does not keep in lists (glIndex): recorded
// as a closure outside glBegin/glEnd, dropped inside, where a closure would
// split the vertex node. Returns true when execution is to be skipped.
bool record_attribute(Context& ctx, Closure closure);

// A vertex attribute command while compiling (glColor, glNormal,
// glSecondaryColor, glFogCoord, glTexCoord, glEdgeFlag) with its value as
// four floats and the components it was given with; `outside` re-issues it
// where the attribute is recorded as a command (see kListAttribs). Returns
// true when execution is to be skipped (GL_COMPILE).
bool record_vertex_attrib(Context& ctx, ListAttrib attrib, const Vec4& value, int size,
                          Closure outside);

// Vertex commands while compiling; each returns true when execution is to
// be skipped (GL_COMPILE).
bool record_begin(Context& ctx, GLenum mode);
bool record_end(Context& ctx);
bool record_vertex(Context& ctx, const Vec4& position);
bool record_material(Context& ctx, GLenum face, GLenum pname, const std::array<GLfloat, 4>& params);

void execute(Context& ctx, GLuint name);
void finish_compile(Context& ctx);

}  // namespace fgl::lists
