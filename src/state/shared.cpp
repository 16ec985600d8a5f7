#include "state/shared.h"

#include "lists/display_list.h"

namespace fgl {

std::shared_ptr<const lists::DisplayList> SharedState::list(GLuint name) {
  std::lock_guard lock(mutex_);
  const auto it = lists_.find(name);
  return it == lists_.end() ? nullptr : it->second;
}

bool SharedState::is_list(GLuint name) {
  std::lock_guard lock(mutex_);
  return lists_.contains(name);
}

GLuint SharedState::gen_lists(GLsizei range) {
  std::lock_guard lock(mutex_);
  GLuint first = 1;  // names are never 0
  for (auto it = lists_.lower_bound(first); it != lists_.end(); ++it) {
    if (it->first >= first + GLuint(range)) break;
    first = it->first + 1;
  }
  for (GLuint i = 0; i < GLuint(range); ++i)
    lists_[first + i] = std::make_shared<const lists::DisplayList>();
  return first;
}

void SharedState::delete_lists(GLuint first, GLsizei range) {
  std::lock_guard lock(mutex_);
  for (auto it = lists_.lower_bound(first); it != lists_.end() && it->first - first < GLuint(range);)
    it = lists_.erase(it);
}

void SharedState::store_list(GLuint name, std::shared_ptr<const lists::DisplayList> list) {
  std::lock_guard lock(mutex_);
  lists_[name] = std::move(list);
}

std::shared_ptr<BufferObject> SharedState::buffer(GLuint name) {
  std::lock_guard lock(mutex_);
  const auto it = buffers_.find(name);
  return it == buffers_.end() ? nullptr : it->second;
}

bool SharedState::is_buffer(GLuint name) { return buffer(name) != nullptr; }

void SharedState::gen_buffers(GLsizei n, GLuint* names) {
  std::lock_guard lock(mutex_);
  for (GLsizei i = 0; i < n; ++i) {
    while (buffers_.contains(next_buffer_name_)) ++next_buffer_name_;
    names[i] = next_buffer_name_;
    buffers_[next_buffer_name_++] = nullptr;  // reserved, created at first bind
  }
}

bool SharedState::delete_buffer(GLuint name) {
  std::lock_guard lock(mutex_);
  return buffers_.erase(name) != 0;
}

std::shared_ptr<BufferObject> SharedState::bind_buffer(GLuint name) {
  std::lock_guard lock(mutex_);
  std::shared_ptr<BufferObject>& object = buffers_[name];
  if (!object) object = std::make_shared<BufferObject>();
  return object;
}

std::shared_ptr<TextureObject> SharedState::texture(GLuint name) {
  std::lock_guard lock(mutex_);
  const auto it = textures_.find(name);
  return it == textures_.end() ? nullptr : it->second;
}

bool SharedState::is_texture(GLuint name) {
  const std::shared_ptr<TextureObject> t = texture(name);
  return t && t->target != 0;  // _mesa_IsTexture: a name never bound is none
}

// _mesa_HashFindFreeKeyBlock without name reuse: after the highest name.
void SharedState::gen_textures(GLsizei n, GLuint* names) {
  std::lock_guard lock(mutex_);
  GLuint next = textures_.empty() ? 1 : textures_.rbegin()->first + 1;
  for (GLsizei i = 0; i < n; ++i) {
    auto object = std::make_shared<TextureObject>();
    object->name = next;
    names[i] = next;
    textures_[next++] = std::move(object);
  }
}

std::shared_ptr<TextureObject> SharedState::delete_texture(GLuint name) {
  std::lock_guard lock(mutex_);
  const auto it = textures_.find(name);
  if (it == textures_.end()) return nullptr;
  std::shared_ptr<TextureObject> object = it->second;
  textures_.erase(it);
  return object;
}

std::shared_ptr<TextureObject> SharedState::bind_texture(GLuint name, GLenum target) {
  std::lock_guard lock(mutex_);
  std::shared_ptr<TextureObject>& object = textures_[name];
  if (!object) {
    object = std::make_shared<TextureObject>();
    object->name = name;
  }
  if (object->target == 0) {
    object->target = target;
    // _mesa_initialize_texture_object: no wrap or filter differs by target
    // among 1D, 2D and 3D.
  }
  return object->target == target ? object : nullptr;
}

std::shared_ptr<TextureObject> SharedState::default_texture(GLenum target) {
  std::lock_guard lock(mutex_);
  std::shared_ptr<TextureObject>& object =
      target == GL_TEXTURE_1D ? default_1d_ : target == GL_TEXTURE_3D ? default_3d_ : default_2d_;
  if (!object) {
    object = std::make_shared<TextureObject>();
    object->target = target;
  }
  return object;
}

}  // namespace fgl
