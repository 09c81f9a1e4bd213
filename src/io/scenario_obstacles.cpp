// Obstacle sets of a scenario file and the prior map (a separate set, or the
// truth with moved, missing and added obstacles). The reader checks structure and
// types; each set is then checked by the scene's own obstacle-set rules
// (validate_obstacle_set: box sizes, circle radii, the one polygon validator),
// named by the set's key path in the file.
#include <filesystem>
#include <set>

#include "hyperspring/io/map_io.hpp"
#include "io/scenario_parts.hpp"
#include "sim/scene_validation.hpp"

namespace hyperspring::io::detail {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kKinds = {"boxes", "circles", "polygons", "maps"};

BoxObstacle read_box(const Reader& r, const YAML::Node& v, const std::string& path) {
  const YAML::Node d = r.mapping(v, path, {"center", "size", "theta"}, {"center", "size"});
  const YAML::Node& cd = d;
  const Vector2d size = r.vec2(cd["size"], join(path, "size"));
  BoxObstacle b;
  b.center = r.vec2(cd["center"], join(path, "center"));
  b.size_x = size.x();
  b.size_y = size.y();
  b.theta = cd["theta"] ? r.angle(cd["theta"], join(path, "theta")) : 0.0;
  return b;
}

Circle read_circle(const Reader& r, const YAML::Node& v, const std::string& path) {
  const YAML::Node d = r.mapping(v, path, {"center", "radius"}, {"center", "radius"});
  const YAML::Node& cd = d;
  Circle c;
  c.center = r.vec2(cd["center"], join(path, "center"));
  c.radius = r.number(cd["radius"], join(path, "radius"));
  return c;
}

ConvexPolygon read_polygon(const Reader& r, const YAML::Node& v, const std::string& path) {
  const YAML::Node d = r.mapping(v, path, {"vertices"}, {"vertices"});
  const YAML::Node& cd = d;
  return ConvexPolygon{r.points(cd["vertices"], join(path, "vertices"), 3)};  // convexity: validate_obstacle_set
}

OccupancyGrid read_map(const Reader& r, const YAML::Node& v, const std::string& path, MapSource* src) {
  const YAML::Node d = r.mapping(v, path, {"file", "grid", "offset"});
  const YAML::Node& cd = d;
  if (cd["grid"] && cd["file"]) r.fail_message(path, "give either 'file' (a ROS map yaml) or 'grid' (inline), not both");
  if (!cd["grid"] && !cd["file"]) r.fail_message(path, "missing key 'file' (a ROS map yaml) or 'grid' (inline)");
  if (cd["grid"]) {
    src->file.clear();  // inline: no file
    src->offset = cd["offset"] ? r.vec2(cd["offset"], join(path, "offset")) : Vector2d::Zero();
    OccupancyGrid g = read_inline_grid(r, cd["grid"], join(path, "grid"));
    g.origin += src->offset;
    return g;
  }
  const std::string fpath = join(path, "file");
  const std::string f = r.string(cd["file"], fpath, "the path of a ROS map yaml (relative to the scenario file)");
  if (f.empty()) r.fail(fpath, "the path of a ROS map yaml (relative to the scenario file)", cd["file"]);
  fs::path file(f);
  if (!file.is_absolute()) file = fs::path(r.base_dir()) / file;
  std::error_code ec;
  if (!fs::exists(fs::status(file, ec))) r.fail_message(fpath, "map file '" + file.string() + "' does not exist");
  if (!fs::is_regular_file(fs::status(file, ec)))
    r.fail_message(fpath, "map file '" + file.string() + "' is not a regular file (a FIFO, a device or a folder)");
  src->file = file.string();
  src->offset = cd["offset"] ? r.vec2(cd["offset"], join(path, "offset")) : Vector2d::Zero();
  OccupancyGrid g;
  try {
    g = load_ros_map(file.string());
  } catch (const std::invalid_argument& e) {
    r.fail_message(fpath, "cannot load map '" + file.string() + "': " + e.what());
  }
  g.origin += src->offset;
  return g;
}

std::size_t count(const ObstacleSet& s, const std::string& kind) {
  if (kind == "boxes") return s.boxes.size();
  if (kind == "circles") return s.circles.size();
  if (kind == "polygons") return s.polygons.size();
  return s.grids.size();
}

std::size_t read_index(const Reader& r, const YAML::Node& v, const std::string& path, std::size_t n,
                       const std::string& kind) {
  const std::string what = n ? "an index into obstacles." + kind + " (0 … " + std::to_string(n - 1) + ")"
                             : "no index (obstacles." + kind + " is empty)";
  if (kind_of(v) != ScalarKind::integer) r.fail(path, what, v);
  const long long i = std::strtoll(v.Scalar().c_str(), nullptr, 10);
  if (i < 0 || static_cast<std::size_t>(i) >= n) r.fail(path, what, v);
  return static_cast<std::size_t>(i);
}

// The prior's obstacle i: the truth's, displaced by d (moving one twice: the last entry wins).
void translate(const ObstacleSet& truth, const std::vector<MapSource>& truth_maps, ObstacleSet* s,
               std::vector<MapSource>* maps, const std::string& kind, std::size_t i, const Vector2d& d) {
  if (kind == "boxes") s->boxes[i].center = truth.boxes[i].center + d;
  else if (kind == "circles") s->circles[i].center = truth.circles[i].center + d;
  else if (kind == "polygons") s->polygons[i].vertices = truth.polygons[i].vertices.rowwise() + d.transpose();
  else {
    s->grids[i].origin = truth.grids[i].origin + d;
    (*maps)[i].offset = truth_maps[i].offset + d;
  }
}

template <class V>
void erase_indices(V* v, const std::set<std::size_t>& drop) {
  V kept;
  for (std::size_t i = 0; i < v->size(); ++i)
    if (!drop.count(i)) kept.push_back((*v)[i]);
  *v = kept;
}

void read_moved(const Reader& r, const YAML::Node& v, const ObstacleSet& truth,
                const std::vector<MapSource>& truth_maps, ObstacleSet* prior, std::vector<MapSource>* maps) {
  const YAML::Node mv = r.mapping(v, "prior_map.moved", kKinds);
  const YAML::Node& cmv = mv;
  for (const std::string& kind : kKinds) {
    const std::string kpath = "prior_map.moved." + kind;
    const YAML::Node items = r.list(cmv[kind], kpath, "a list of {index, offset}");
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string ipath = join(kpath, i);
      const YAML::Node e = r.mapping(items[i], ipath, {"index", "offset"}, {"index", "offset"});
      const YAML::Node& ce = e;
      const std::size_t idx = read_index(r, ce["index"], join(ipath, "index"), count(truth, kind), kind);
      translate(truth, truth_maps, prior, maps, kind, idx, r.vec2(ce["offset"], join(ipath, "offset")));
    }
  }
}

void read_missing(const Reader& r, const YAML::Node& v, const ObstacleSet& truth, ObstacleSet* prior,
                  std::vector<MapSource>* maps) {
  const YAML::Node ms = r.mapping(v, "prior_map.missing", kKinds);
  const YAML::Node& cms = ms;
  for (const std::string& kind : kKinds) {
    const std::string kpath = "prior_map.missing." + kind;
    const YAML::Node items = r.list(cms[kind], kpath, "a list of indices into obstacles." + kind);
    std::set<std::size_t> drop;
    for (std::size_t i = 0; i < items.size(); ++i)
      drop.insert(read_index(r, items[i], join(kpath, i), count(truth, kind), kind));
    if (kind == "boxes") erase_indices(&prior->boxes, drop);
    else if (kind == "circles") erase_indices(&prior->circles, drop);
    else if (kind == "polygons") erase_indices(&prior->polygons, drop);
    else {
      erase_indices(&prior->grids, drop);
      erase_indices(maps, drop);
    }
  }
}

}  // namespace

void read_obstacle_set(const Reader& r, const YAML::Node& v, const std::string& path, ObstacleSet* out,
                       std::vector<MapSource>* maps) {
  std::vector<std::string> keys = kKinds;
  keys.push_back("unknown_is_occupied");
  if (path == "obstacles") keys.push_back("movers");  // the truth only: read by read_movers
  const YAML::Node d = r.mapping(v, path, keys);
  const YAML::Node& cd = d;
  for (const std::string& kind : kKinds) {
    const std::string kpath = join(path, kind);
    const YAML::Node items = r.list(cd[kind], kpath, "a list of " + kind);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string ipath = join(kpath, i);
      if (kind == "boxes") out->boxes.push_back(read_box(r, items[i], ipath));
      else if (kind == "circles") out->circles.push_back(read_circle(r, items[i], ipath));
      else if (kind == "polygons") out->polygons.push_back(read_polygon(r, items[i], ipath));
      else {
        MapSource src;
        out->grids.push_back(read_map(r, items[i], ipath, &src));
        maps->push_back(src);
      }
    }
  }
  out->grid_unknown_is_occupied =
      cd["unknown_is_occupied"] ? r.boolean(cd["unknown_is_occupied"], join(path, "unknown_is_occupied")) : false;
  try {
    hyperspring::detail::validate_obstacle_set(*out, path);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(r.source() + ": " + e.what());
  }
}

void read_prior_map(const Reader& r, const YAML::Node& v, const ObstacleSet& truth,
                    const std::vector<MapSource>& truth_maps, ObstacleSet* out, std::vector<MapSource>* maps) {
  const YAML::Node d = r.mapping(v, "prior_map", {"same_as_truth", "obstacles", "missing", "moved", "added"});
  const YAML::Node& cd = d;
  if (cd["obstacles"]) {
    for (const char* k : {"missing", "moved", "added", "same_as_truth"})
      if (cd[k])
        r.fail_message(std::string("prior_map.") + k,
                       "not allowed together with prior_map.obstacles (give either a separate obstacle set or "
                       "differences from the truth)");
    read_obstacle_set(r, cd["obstacles"], "prior_map.obstacles", out, maps);
    return;
  }
  if (cd["same_as_truth"]) r.boolean(cd["same_as_truth"], "prior_map.same_as_truth");
  *out = truth;
  *maps = truth_maps;
  read_moved(r, cd["moved"], truth, truth_maps, out, maps);
  read_missing(r, cd["missing"], truth, out, maps);
  if (cd["added"]) {
    ObstacleSet add;
    std::vector<MapSource> add_maps;
    read_obstacle_set(r, cd["added"], "prior_map.added", &add, &add_maps);
    out->boxes.insert(out->boxes.end(), add.boxes.begin(), add.boxes.end());
    out->circles.insert(out->circles.end(), add.circles.begin(), add.circles.end());
    out->polygons.insert(out->polygons.end(), add.polygons.begin(), add.polygons.end());
    out->grids.insert(out->grids.end(), add.grids.begin(), add.grids.end());
    maps->insert(maps->end(), add_maps.begin(), add_maps.end());
  }
}

}  // namespace hyperspring::io::detail
