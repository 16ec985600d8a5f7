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

}  // namespace fgl
