#include "lists/display_list.h"

#include "state/shared.h"
#include "tnl/assembly.h"
#include "tnl/lighting.h"
#include "tnl/pipeline.h"

#include <algorithm>
#include <new>

namespace fgl::lists {

namespace {

Compiler* active_compiler(const Context& ctx) {
  return ctx.lists->call_depth == 0 ? ctx.lists->compiler.get() : nullptr;
}

// How each per-vertex attribute is compiled, replayed and made current:
// the one table behind recording, playback and loopback.
struct ListAttribInfo {
  // glColor and glNormal are kept as the list's value wherever they are
  // given, for the list's vertices from there to its end (FixedGL's model
  // of Mesa's ATTR opcodes and copies to current, exact on the list
  // scenes). The others follow vbo_save's vertex format: per vertex only
  // when given between glBegin and glEnd, until the vertex node ends
  // (compile_vertex_list resets the format); outside they are commands.
  bool whole_list;
  tnl::VboAttrib vbo_attrib;  // its place in the immediate-mode vertex format
  // The immediate-mode command with `size` components (loopback, and the
  // attributes of loose vertices replayed inside glBegin/glEnd).
  void (*replay)(const Vec4& v, int size);
};

template <int kUnit>
void replay_texcoord(const Vec4& v, int size) {
  constexpr GLenum unit = GL_TEXTURE0 + kUnit;
  switch (size) {
    case 1: glMultiTexCoord1fv(unit, v.data()); break;
    case 2: glMultiTexCoord2fv(unit, v.data()); break;
    case 3: glMultiTexCoord3fv(unit, v.data()); break;
    default: glMultiTexCoord4fv(unit, v.data()); break;
  }
}

template <int kUnit>
constexpr ListAttribInfo texcoord_info() {
  return {false, tnl::texcoord_attrib(kUnit), replay_texcoord<kUnit>};
}

const ListAttribInfo kListAttribs[kListAttribCount] = {
    {true, tnl::VboAttrib::kNormal, [](const Vec4& v, int) { glNormal3fv(v.data()); }},
    {true, tnl::VboAttrib::kColor, [](const Vec4& v, int) { glColor4fv(v.data()); }},
    {false, tnl::VboAttrib::kSecondaryColor, [](const Vec4& v, int) { glSecondaryColor3fv(v.data()); }},
    {false, tnl::VboAttrib::kFogCoord, [](const Vec4& v, int) { glFogCoordf(v[0]); }},
    texcoord_info<0>(), texcoord_info<1>(), texcoord_info<2>(), texcoord_info<3>(),
    texcoord_info<4>(), texcoord_info<5>(), texcoord_info<6>(), texcoord_info<7>(),
    // Kept as the float Mesa keeps (glEdgeFlag(7) stores 7.0, see CurrentState).
    {false, tnl::VboAttrib::kEdgeFlag, [](const Vec4& v, int) { glEdgeFlag(GLboolean(v[0])); }},
};

constexpr uint32_t bit(int attrib) { return 1u << attrib; }

uint32_t whole_list_attribs() {
  uint32_t mask = 0;
  for (int a = 0; a < kListAttribCount; ++a)
    if (kListAttribs[a].whole_list) mask |= bit(a);
  return mask;
}

// Calls f(attribute index) for each attribute in `mask`, in table order.
template <class F>
void for_each_attrib(uint32_t mask, F&& f) {
  for (int a = 0; a < kListAttribCount; ++a)
    if (mask & bit(a)) f(a);
}

// Closes the open vertex node: later commands come after its drawing.
void close_node(Compiler& c) {
  if (c.node) {
    // A command between a compiled glBegin and glEnd splits the primitive:
    // this node ends the part before it, record_vertex starts the rest.
    if (c.inside_begin_end && !c.node->prims.empty())
      c.node->prims.back().count = c.node->position.size() - c.node->prims.back().start;
    if (!c.node->prims.empty()) {
      c.node->final_set = c.attrib_set;
      c.node->final_value = c.attrib;
      c.list->commands.emplace_back(std::move(*c.node));
      c.attribs_pending = false;
    }
    c.node.reset();
  }
  // The node's vertex format ends with it.
  for_each_attrib(c.attrib_set & ~whole_list_attribs(), [&](int a) { c.attrib_size[size_t(a)] = 0; });
  c.attrib_set &= whole_list_attribs();
}

// Makes the attributes the list has given current before the next command.
// Replayed inside glBegin/glEnd (a list of loose vertices called there),
// they are the attribute commands themselves, for the vertices that follow.
void apply_pending_attribs(Compiler& c) {
  if (!c.attribs_pending) return;
  c.attribs_pending = false;
  const uint32_t set = c.attrib_set & whole_list_attribs();
  const std::array<Vec4, kListAttribCount> value = c.attrib;
  const std::array<int, kListAttribCount> size = c.attrib_size;
  c.list->commands.emplace_back(Closure([=] {
    Context* ctx = current_context();
    if (!ctx) return;
    for_each_attrib(set, [&](int a) {
      if (ctx->inside_begin_end)
        kListAttribs[a].replay(value[size_t(a)], size[size_t(a)]);
      else
        tnl::set_current_attrib(*ctx, kListAttribs[a].vbo_attrib, value[size_t(a)]);
    });
  }));
}

VertexNode& open_node(Compiler& c) {
  if (!c.node) c.node = std::make_unique<VertexNode>();
  return *c.node;
}

bool skip_execution(const Compiler& c) { return c.mode == GL_COMPILE; }

// A list that outgrows memory loses the command being compiled and records
// GL_OUT_OF_MEMORY, as Mesa's dlist and vbo_save allocations do; what the
// list holds stays valid (emplace_back's strong guarantee).
template <class Compile>
void compile_or_out_of_memory(Context& ctx, Compile&& compile) {
  try {
    compile();
  } catch (const std::bad_alloc&) {
    ctx.record_error(GL_OUT_OF_MEMORY);
  }
}

// Adds vertex `i`'s value of one attribute to its column: the list's value
// when it has given one, else "unset" (once the column exists; before the
// first value it stays empty).
void append_attrib(VertexNode::Attrib& col, size_t i, bool set, const Vec4& value, int size) {
  if (!set && col.value.empty()) return;
  if (col.value.empty()) {  // earlier vertices of the node take the current value
    col.value.resize(i);
    col.set.resize(i, 0);
  }
  col.value.push_back(set ? value : Vec4{});
  col.set.push_back(set);
  if (set && size > col.size) col.size = size;
}

// Appends a vertex to the open node; if memory runs out part-way, the
// node's arrays are cut back to what they were before the exception leaves.
void append_vertex(Compiler& c, const Vec4& position) {
  VertexNode& n = open_node(c);
  if (n.prims.empty()) n.prims.push_back({c.begin_mode, 0, 0});  // the rest of a split one
  const size_t before = n.position.size();
  std::array<bool, kListAttribCount> had_column;
  for (int a = 0; a < kListAttribCount; ++a) had_column[size_t(a)] = n.varying(ListAttrib(a));
  try {
    n.position.push_back(position);
    for (int a = 0; a < kListAttribCount; ++a)
      append_attrib(n.attribs[size_t(a)], before, c.attrib_set & bit(a), c.attrib[size_t(a)],
                    c.attrib_size[size_t(a)]);
  } catch (const std::bad_alloc&) {
    n.position.resize(before);
    for (int a = 0; a < kListAttribCount; ++a) {
      VertexNode::Attrib& col = n.attribs[size_t(a)];
      const size_t keep = had_column[size_t(a)] ? before : 0;
      col.value.resize(std::min(col.value.size(), keep));
      col.set.resize(std::min(col.set.size(), keep));
    }
    throw;
  }
}

// compile_vertex_list's merging: a primitive joins the previous one of the
// same mode, except the modes that cannot be concatenated; triangle strips
// are joined through degenerate triangles that keep the winding.
struct MergedPrim {
  GLenum mode;
  std::vector<uint32_t> indices;
};

std::vector<MergedPrim> merge_prims(const VertexNode& node) {
  std::vector<MergedPrim> merged;
  for (const VertexNode::Prim& p : node.prims) {
    if (p.count == 0) continue;
    const bool mergeable = p.mode != GL_LINE_LOOP && p.mode != GL_TRIANGLE_FAN &&
                           p.mode != GL_QUAD_STRIP && p.mode != GL_POLYGON;
    if (!merged.empty() && mergeable && merged.back().mode == p.mode) {
      std::vector<uint32_t>& idx = merged.back().indices;
      if (p.mode == GL_TRIANGLE_STRIP) {
        const size_t tri_count = idx.size() - 2;
        const uint32_t last = idx.back();
        idx.push_back(last);
        idx.push_back(uint32_t(p.start));
        if (tri_count % 2) idx.push_back(uint32_t(p.start));
      }
      for (size_t i = 0; i < p.count; ++i) idx.push_back(uint32_t(p.start + i));
      continue;
    }
    MergedPrim m{p.mode, {}};
    for (size_t i = 0; i < p.count; ++i) m.indices.push_back(uint32_t(p.start + i));
    merged.push_back(std::move(m));
  }
  return merged;
}

// vbo_save_playback_vertex_list_loopback: the node's vertices as the
// immediate-mode commands, the last primitive left open.
void loop_back_node(const VertexNode& node) {
  for (size_t p = 0; p < node.prims.size(); ++p) {
    const VertexNode::Prim& prim = node.prims[p];
    glBegin(prim.mode);
    for (size_t i = prim.start; i < prim.start + prim.count; ++i) {
      for (const VertexNode::MaterialChange& m : node.materials)
        if (m.vertex == i) glMaterialfv(m.face, m.pname, m.params.data());
      for (int a = 0; a < kListAttribCount; ++a) {
        const VertexNode::Attrib& col = node.attribs[size_t(a)];
        if (col.set_at(i)) kListAttribs[a].replay(col.value[i], col.size);
      }
      glVertex4fv(node.position[i].data());
    }
    if (p + 1 < node.prims.size()) glEnd();
  }
}

// The node's materials in order of use: the current one, then one after
// each change. Applying the changes leaves the last one current, as
// Mesa's copy to current after the node does.
std::vector<Material> vertex_materials(Context& ctx, const VertexNode& node) {
  std::vector<Material> materials{ctx.lighting.material};
  for (const VertexNode::MaterialChange& m : node.materials) {
    glMaterialfv(m.face, m.pname, m.params.data());
    materials.push_back(ctx.lighting.material);
  }
  return materials;
}

// Index into vertex_materials of each vertex's material.
std::vector<uint32_t> material_of_vertex(const VertexNode& node) {
  std::vector<uint32_t> index(node.position.size(), 0);
  size_t applied = 0;
  for (size_t i = 0; i < index.size(); ++i) {
    while (applied < node.materials.size() && node.materials[applied].vertex <= i) ++applied;
    index[i] = uint32_t(applied);
  }
  return index;
}

bool varies_shininess(const VertexNode& node) {
  for (const VertexNode::MaterialChange& m : node.materials)
    if (m.pname == GL_SHININESS) return true;
  return false;
}

// The batch of one merged primitive of a node: each vertex's attributes
// from the node where it gave them, else the current ones.
void fill_batch(Context& ctx, const VertexNode& node, const MergedPrim& m,
                const std::vector<Material>& materials,
                const std::vector<uint32_t>& material_index) {
  const Vec4 current_color = tnl::vertex_color(ctx);
  const CurrentState& cur = ctx.current;
  const auto& at = node.attribs;
  const VertexNode::Attrib &color = at[kListColor], &normal = at[kListNormal],
                           &secondary = at[kListSecondaryColor], &fog = at[kListFogCoord],
                           &edge = at[kListEdgeFlag];
  VertexBatch& b = ctx.batch;
  b.clear();
  b.materials = materials;
  b.varying_shininess = materials.size() > 1 && varies_shininess(node);
  b.edge_varying = node.varying(kListEdgeFlag);
  b.secondary_color_varying = node.varying(kListSecondaryColor);
  for (uint32_t i : m.indices) {
    b.position.push_back(node.position[i]);
    b.color.push_back(color.set_at(i) ? color.value[i] : current_color);
    const Vec4& n = normal.set_at(i) ? normal.value[i] : Vec4{};
    b.normal.push_back(normal.set_at(i) ? Vec3{n[0], n[1], n[2]} : cur.normal);
    b.secondary_color.push_back(secondary.set_at(i) ? secondary.value[i] : cur.secondary_color);
    b.fog_coord.push_back(fog.set_at(i) ? fog.value[i][0] : cur.fog_coord);
    raster::for_each_unit(ctx.texcoord_units, [&](size_t u) {  // the units whose coordinates are read
      const VertexNode::Attrib& texcoord = at[size_t(texcoord_list_attrib(int(u)))];
      b.texcoord[u].push_back(texcoord.set_at(i) ? texcoord.value[i] : cur.texcoord[u]);
    });
    b.edge.push_back(b.drawn_edge(edge.set_at(i) ? edge.value[i][0] : cur.edge_flag));
    b.material_index.push_back(material_index[i]);
  }
}

// vbo_save_playback_vertex_list: the node's primitives as indexed draws,
// unset attributes from the current state, then the node's final
// attributes become current.
void play_node(Context& ctx, const VertexNode& node) {
  // A node starts with its glBegin, which cannot nest (Mesa's draw_begins).
  if (ctx.inside_begin_end) return ctx.record_error(GL_INVALID_OPERATION);
  tnl::flush_for_draw(ctx);
  if (node.loopback) return loop_back_node(node);
  const std::vector<Material> materials = vertex_materials(ctx, node);
  const std::vector<uint32_t> material_index = material_of_vertex(node);
  for (const MergedPrim& m : merge_prims(node)) {
    fill_batch(ctx, node, m, materials, material_index);
    tnl::draw_batch(ctx, m.mode, ctx.batch.size(), tnl::DrawKind::kIndexed,
                    node.varying(kListColor));
    ctx.batch.clear();
  }
  tnl::flush_draw_module(ctx);  // the node was one draw
  for_each_attrib(node.final_set, [&](int a) {
    tnl::copy_list_value_to_current(ctx, kListAttribs[a].vbo_attrib, node.final_value[size_t(a)]);
  });
}

}  // namespace

bool compiling(const Context& ctx) { return active_compiler(ctx) != nullptr; }

bool inside_compiled_begin_end(const Context& ctx) {
  const Compiler* c = active_compiler(ctx);
  return c && c->inside_begin_end;
}

void compile_error(Context& ctx, GLenum error) {
  Compiler& c = *active_compiler(ctx);
  // Not a split of the open vertex node: Mesa's error opcode goes into the
  // list ahead of the node, which is emitted when it is closed.
  compile_or_out_of_memory(ctx, [&] {
    c.list->commands.emplace_back(Closure([error] {
      if (Context* x = current_context()) x->record_error(error);
    }));
  });
  if (c.mode == GL_COMPILE_AND_EXECUTE) ctx.record_error(error);
}

bool record(Context& ctx, Closure closure) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  // ASSERT_OUTSIDE_SAVE_BEGIN_END: illegal between a compiled glBegin/glEnd.
  if (c->inside_begin_end) {
    compile_error(ctx, GL_INVALID_OPERATION);
    return true;
  }
  return record_anywhere(ctx, std::move(closure));
}

bool record_anywhere(Context& ctx, Closure closure) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  compile_or_out_of_memory(ctx, [&] {
    close_node(*c);
    apply_pending_attribs(*c);
    c->list->commands.emplace_back(std::move(closure));
  });
  return skip_execution(*c);
}

bool record_call(Context& ctx, Closure closure) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  if (c->inside_begin_end) {
    if (c->node && !c->node->prims.empty()) c->node->loopback = true;
    compile_or_out_of_memory(ctx, [&] { close_node(*c); });
    c->inside_begin_end = false;
  }
  return record_anywhere(ctx, std::move(closure));
}

bool record_attribute(Context& ctx, Closure closure) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  if (c->inside_begin_end) return skip_execution(*c);
  return record_anywhere(ctx, std::move(closure));
}

bool record_begin(Context& ctx, GLenum mode) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  // save_Begin: a bad mode or a nested glBegin is compiled as the error.
  if (mode > GL_POLYGON || c->inside_begin_end) {
    compile_error(ctx, mode > GL_POLYGON ? GL_INVALID_ENUM : GL_INVALID_OPERATION);
    return true;
  }
  compile_or_out_of_memory(ctx, [&] {  // if it fails, record_vertex starts the primitive
    VertexNode& n = open_node(*c);
    n.prims.push_back({mode, n.position.size(), 0});
  });
  c->inside_begin_end = true;
  c->begin_mode = mode;
  return skip_execution(*c);
}

bool record_end(Context& ctx) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  // save_End outside a compiled glBegin: a glEnd for the glBegin that will
  // be current when the list runs.
  if (!c->inside_begin_end) return record_anywhere(ctx, [] { glEnd(); });
  if (c->node && c->inside_begin_end && !c->node->prims.empty())
    c->node->prims.back().count = c->node->position.size() - c->node->prims.back().start;
  c->inside_begin_end = false;
  return skip_execution(*c);
}

bool record_vertex(Context& ctx, const Vec4& position) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  // A loose vertex (save_Attr32bit of the position) is replayed as glVertex,
  // so a list of them called between glBegin and glEnd adds to that primitive.
  if (!c->inside_begin_end)
    return record_anywhere(ctx, [position] { glVertex4fv(position.data()); });
  compile_or_out_of_memory(ctx, [&] { append_vertex(*c, position); });  // or it is dropped
  return skip_execution(*c);
}

bool record_vertex_attrib(Context& ctx, ListAttrib attrib, const Vec4& value, int size,
                          Closure outside) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  const ListAttribInfo& info = kListAttribs[attrib];
  if (!info.whole_list && !c->inside_begin_end) return record_anywhere(ctx, std::move(outside));
  c->attrib[size_t(attrib)] = value;
  c->attrib_set |= bit(attrib);
  // The format's size only grows while the node lasts (vbo_save's fixup_vertex).
  c->attrib_size[size_t(attrib)] = std::max(c->attrib_size[size_t(attrib)], size);
  if (info.whole_list) c->attribs_pending = true;
  return skip_execution(*c);
}

bool record_material(Context& ctx, GLenum face, GLenum pname, const std::array<GLfloat, 4>& params) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  if (!c->inside_begin_end)
    return record_anywhere(ctx, [=] { glMaterialfv(face, pname, params.data()); });
  compile_or_out_of_memory(ctx, [&] {
    VertexNode& n = open_node(*c);
    n.materials.push_back({n.position.size(), face, pname, params});
  });
  return skip_execution(*c);
}

void finish_compile(Context& ctx) {
  Compiler& c = *ctx.lists->compiler;
  compile_or_out_of_memory(ctx, [&] {
    close_node(c);
    apply_pending_attribs(c);  // a list that ends on glColor still sets it
  });
  ctx.shared->store_list(c.name, std::shared_ptr<const DisplayList>(std::move(c.list)));
  ctx.lists->compiler.reset();
}

void execute(Context& ctx, GLuint name) {
  ListState& ls = *ctx.lists;
  if (ls.call_depth >= kMaxListNesting) return;
  // Held while it runs: it survives glDeleteLists, inside it or in another
  // context of the share group.
  const std::shared_ptr<const DisplayList> list = ctx.shared->list(name);
  if (!list) return;
  ++ls.call_depth;
  for (const Command& cmd : list->commands) {
    if (const Closure* f = std::get_if<Closure>(&cmd)) {
      (*f)();
      continue;
    }
    try {
      play_node(ctx, std::get<VertexNode>(cmd));
    } catch (const std::bad_alloc&) {
      // The node's copy into the vertex batch (or its draw) did not fit:
      // the node is not drawn, the next command runs.
      ctx.batch.clear();
      ctx.record_error(GL_OUT_OF_MEMORY);
    }
  }
  --ls.call_depth;
}

}  // namespace fgl::lists
