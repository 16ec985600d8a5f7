#include "lists/display_list.h"

#include "state/shared.h"
#include "tnl/assembly.h"
#include "tnl/lighting.h"
#include "tnl/pipeline.h"

#include <new>

namespace fgl::lists {

namespace {

Compiler* active_compiler(const Context& ctx) {
  return ctx.lists->call_depth == 0 ? ctx.lists->compiler.get() : nullptr;
}

// Closes the open vertex node: later commands come after its drawing.
void close_node(Compiler& c) {
  if (!c.node) return;
  // A command between a compiled glBegin and glEnd splits the primitive:
  // this node ends the part before it, record_vertex starts the rest.
  if (c.inside_begin_end && !c.node->prims.empty())
    c.node->prims.back().count = c.node->position.size() - c.node->prims.back().start;
  if (!c.node->prims.empty()) {
    c.node->final_color_set = c.color_set;
    c.node->final_color = c.color;
    c.node->final_normal_set = c.normal_set;
    c.node->final_normal = c.normal;
    c.list->commands.emplace_back(std::move(*c.node));
    c.attribs_pending = false;
  }
  c.node.reset();
}

// Makes the attributes the list has given current before the next command.
// Replayed inside glBegin/glEnd (a list of loose vertices called there),
// they are the attribute commands themselves, for the vertices that follow.
void apply_pending_attribs(Compiler& c) {
  if (!c.attribs_pending) return;
  c.attribs_pending = false;
  const bool color_set = c.color_set, normal_set = c.normal_set;
  const Vec4 color = c.color;
  const Vec3 normal = c.normal;
  c.list->commands.emplace_back(Closure([=] {
    Context* ctx = current_context();
    if (!ctx) return;
    if (ctx->inside_begin_end) {
      if (color_set) glColor4fv(color.data());
      if (normal_set) glNormal3fv(normal.data());
      return;
    }
    if (color_set) {
      ctx->current.color = color;
      if (ctx->lighting.color_material) tnl::track_color_material(*ctx);
    }
    if (normal_set) ctx->current.normal = normal;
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

// Appends a vertex to the open node; if memory runs out part-way, the
// node's arrays are cut back to equal lengths before the exception leaves.
void append_vertex(Compiler& c, const Vec4& position) {
  VertexNode& n = open_node(c);
  if (n.prims.empty()) n.prims.push_back({c.begin_mode, 0, 0});  // the rest of a split one
  const size_t before = n.position.size();
  try {
    n.position.push_back(position);
    n.color.push_back(c.color);
    n.color_set.push_back(c.color_set);
    n.normal.push_back(c.normal);
    n.normal_set.push_back(c.normal_set);
  } catch (const std::bad_alloc&) {
    n.position.resize(before);
    n.color.resize(before);
    n.color_set.resize(before);
    n.normal.resize(before);
    n.normal_set.resize(before);
    throw;
  }
  // A colour the list gave is part of the node's vertex format.
  if (c.color_set) n.color_varying = true;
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
      if (node.color_set[i]) glColor4fv(node.color[i].data());
      if (node.normal_set[i]) glNormal3fv(node.normal[i].data());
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

// vbo_save_playback_vertex_list: the node's primitives as indexed draws,
// unset attributes from the current state, then the node's final
// attributes become current.
void play_node(Context& ctx, const VertexNode& node) {
  // A node starts with its glBegin, which cannot nest (Mesa's draw_begins).
  if (ctx.inside_begin_end) return ctx.record_error(GL_INVALID_OPERATION);
  if (node.loopback) return loop_back_node(node);
  tnl::flush_vertices(ctx);
  const Vec4 current_color = tnl::vertex_color(ctx);
  const std::vector<Material> materials = vertex_materials(ctx, node);
  const std::vector<uint32_t> material_index = material_of_vertex(node);
  for (const MergedPrim& m : merge_prims(node)) {
    VertexBatch& b = ctx.batch;
    b.clear();
    b.materials = materials;
    b.varying_shininess = materials.size() > 1 && varies_shininess(node);
    for (uint32_t i : m.indices) {
      b.position.push_back(node.position[i]);
      b.color.push_back(node.color_set[i] ? node.color[i] : current_color);
      b.normal.push_back(node.normal_set[i] ? node.normal[i] : ctx.current.normal);
      b.secondary_color.push_back(ctx.current.secondary_color);
      b.fog_coord.push_back(ctx.current.fog_coord);
      b.edge.push_back(ctx.current.edge_flag == 1.0f);
      b.material_index.push_back(material_index[i]);
    }
    tnl::draw_batch(ctx, m.mode, b.size(), tnl::DrawKind::kIndexed, node.color_varying);
    b.clear();
  }
  tnl::flush_draw_module(ctx);  // the node was one draw
  if (node.final_color_set) {
    ctx.current.color = node.final_color;
    if (ctx.lighting.color_material) tnl::track_color_material(ctx);
  }
  if (node.final_normal_set) ctx.current.normal = node.final_normal;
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

bool record_color(Context& ctx, const Vec4& color) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  c->color = color;
  c->color_set = true;
  c->attribs_pending = true;
  return skip_execution(*c);
}

bool record_normal(Context& ctx, const Vec3& normal) {
  Compiler* c = active_compiler(ctx);
  if (!c) return false;
  c->normal = normal;
  c->normal_set = true;
  c->attribs_pending = true;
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
