// What the contexts of one share group have in common (GLX's share lists,
// OSMesa's sharelist; Mesa's gl_shared_state): display lists and buffer
// objects. Contexts of a group may be current in different threads at once,
// so every access takes the group's lock, and objects are handed out as
// shared_ptr: a list being played or a buffer being drawn from stays alive
// when another context deletes its name meanwhile.
#pragma once

#include <GL/gl.h>

#include <map>
#include <memory>
#include <mutex>

#include "state/context.h"

namespace fgl {

namespace lists {
struct DisplayList;
}

class SharedState {
 public:
  // Display lists (GL 1.x 5.4).
  std::shared_ptr<const lists::DisplayList> list(GLuint name);
  bool is_list(GLuint name);
  // The first of `range` consecutive unused names, reserved as empty lists.
  GLuint gen_lists(GLsizei range);
  void delete_lists(GLuint first, GLsizei range);
  void store_list(GLuint name, std::shared_ptr<const lists::DisplayList> list);

  // Buffer objects (GL 1.5 2.9). A name glGenBuffers reserved has no object
  // until it is first bound.
  std::shared_ptr<BufferObject> buffer(GLuint name);
  bool is_buffer(GLuint name);
  void gen_buffers(GLsizei n, GLuint* names);
  // False when the name was not in use.
  bool delete_buffer(GLuint name);
  // The object named `name`, made now if this is its first binding.
  std::shared_ptr<BufferObject> bind_buffer(GLuint name);

  // Texture objects (GL 1.1). Names glGenTextures reserved have no object
  // until first bound; name 0 is the group's default texture of each target
  // (Mesa's Shared->DefaultTex).
  std::shared_ptr<TextureObject> texture(GLuint name);
  bool is_texture(GLuint name);
  void gen_textures(GLsizei n, GLuint* names);
  // The object removed, or nullptr when the name had none.
  std::shared_ptr<TextureObject> delete_texture(GLuint name);
  // The object named `name`, made now for `target` at its first binding;
  // nullptr when it exists for another target.
  std::shared_ptr<TextureObject> bind_texture(GLuint name, GLenum target);
  std::shared_ptr<TextureObject> default_texture(GLenum target);

 private:
  std::mutex mutex_;
  std::map<GLuint, std::shared_ptr<const lists::DisplayList>> lists_;
  std::map<GLuint, std::shared_ptr<BufferObject>> buffers_;
  GLuint next_buffer_name_ = 1;
  std::map<GLuint, std::shared_ptr<TextureObject>> textures_;
  std::shared_ptr<TextureObject> default_1d_, default_2d_, default_3d_;
};

}  // namespace fgl
