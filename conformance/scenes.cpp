#include "scene.h"

#include <set>
#include <stdexcept>

std::vector<Scene> all_scenes() {
  std::vector<Scene> scenes;
  add_raster_scenes(scenes);
  add_transform_scenes(scenes);
  add_batching_scenes(scenes);
  add_array_scenes(scenes);
  add_lighting_scenes(scenes);
  add_stress_scenes(scenes);
  add_stress_suite_scenes(scenes);
  add_list_scenes(scenes);
  add_list_attrib_scenes(scenes);
  add_fragment_scenes(scenes);
  add_accum_scenes(scenes);
  add_line_scenes(scenes);
  add_bitmap_scenes(scenes);
  add_pixel_scenes(scenes);
  add_clip_plane_scenes(scenes);
  add_polygon_mode_scenes(scenes);
  add_fog_scenes(scenes);
  add_texture_scenes(scenes);
  add_texture3d_scenes(scenes);
  add_multitexture_scenes(scenes);
  add_depth_texture_scenes(scenes);
  add_gl14_scenes(scenes);
  add_eval_scenes(scenes);
  add_random_scenes(scenes);
  // Names key the output files and --filter; a duplicate is a corpus bug.
  std::set<std::string> names;
  for (const Scene& s : scenes)
    if (!names.insert(s.name).second) throw std::logic_error("duplicate scene name " + s.name);
  return scenes;
}
