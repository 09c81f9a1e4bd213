// Bindings for the ROS map reader (hyperspring/io/map_io.hpp): read_pgm, load_ros_map,
// the nav2 pixel rules for images Python decodes itself (PNG through Pillow), and
// ROS nav_msgs/OccupancyGrid data arrays. Images are read in place (no copy).
#include "common.hpp"
#include "hyperspring/io/map_io.hpp"

namespace hyperspring::bindings {

namespace {

io::MapMode parse_mode(const std::string& mode, bool negate, double occupied_thresh, double free_thresh) {
  io::MapMode m;
  if (mode == "trinary") m.kind = io::MapMode::Kind::trinary;
  else if (mode == "scale") m.kind = io::MapMode::Kind::scale;
  else if (mode == "raw") m.kind = io::MapMode::Kind::raw;
  else throw py::value_error("mode must be one of trinary, scale, raw, got '" + mode + "'");
  if (!(occupied_thresh >= 0.0 && occupied_thresh <= 1.0))
    throw py::value_error("occupied_thresh must be in [0, 1], got " + std::to_string(occupied_thresh));
  if (!(free_thresh >= 0.0 && free_thresh <= occupied_thresh))
    throw py::value_error("free_thresh must be in [0, occupied_thresh], got " + std::to_string(free_thresh));
  m.negate = negate;
  m.occupied_thresh = occupied_thresh;
  m.free_thresh = free_thresh;
  return m;
}

// An image array (H, W) or (H, W, C), C in 1..4, of unsigned 8- or 16-bit (or bool / small int)
// samples as a view; `keep` holds the (possibly converted) array alive.
io::ImageView image_view(const py::array& image, int maxval, py::object* keep) {
  if (image.ndim() != 2 && image.ndim() != 3)
    throw py::value_error("image must have shape (height, width) or (height, width, channels)");
  const char kind = image.dtype().kind();
  if (kind != 'u' && kind != 'i' && kind != 'b')
    throw py::value_error("image samples must be integers, got dtype " + py::str(image.dtype()).cast<std::string>());
  io::ImageView v;
  v.height = static_cast<int>(image.shape(0));
  v.width = static_cast<int>(image.shape(1));
  v.channels = image.ndim() == 3 ? static_cast<int>(image.shape(2)) : 1;
  v.maxval = maxval;
  io::check_map_size(static_cast<long long>(image.shape(0)), static_cast<long long>(image.shape(1)), "image");
  if (image.dtype().itemsize() == 1 && maxval <= 255) {
    auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(image);
    if (!a) throw py::value_error("image: cannot read the samples as 8-bit");
    v.u8 = a.data();
    *keep = a;
  } else {
    auto a = py::array_t<std::uint16_t, py::array::c_style | py::array::forcecast>::ensure(image);
    if (!a) throw py::value_error("image: cannot read the samples as 16-bit");
    v.u16 = a.data();
    *keep = a;
  }
  return v;
}

}  // namespace

void bind_maps(py::module_& m) {
  m.attr("MAX_MAP_PIXELS") = io::kMaxMapPixels;
  m.def(
      "read_pgm",
      [](const std::string& path) {
        const io::GreyImage img = io::read_pgm(path);
        py::array_t<std::uint16_t> a({img.height, img.width});
        std::copy(img.pixels.begin(), img.pixels.end(), a.mutable_data());
        return py::make_tuple(a, img.maxval);
      },
      py::arg("path"), "(image (H, W) uint16, row 0 the top; maxval) of a P5 or P2 PGM.");
  m.def("load_ros_map", &io::load_ros_map, py::arg("yaml_path"), "A ROS map_server map (YAML + PGM) as an OccupancyGrid.");
  m.def(
      "map_image_to_grid",
      [](const std::string& yaml_path, const py::array& image, int maxval) {
        const io::MapMetadata meta = io::read_map_metadata(yaml_path);
        py::object keep;
        const io::ImageView v = image_view(image, maxval, &keep);
        return io::grid_from_view(v, meta.mode, meta.resolution, meta.origin);
      },
      py::arg("yaml_path"), py::arg("image"), py::arg("maxval"),
      "The grid of an already-decoded image (H, W) or (H, W, C) (C: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; "
      "row 0 the top) under the map YAML's resolution, origin and mode (nav2 map_io rules).");
  m.def(
      "map_pixel_values",
      [](const py::array& image, int maxval, const std::string& mode, bool negate, double occupied_thresh,
         double free_thresh, bool cells) {
        py::object keep;
        const io::ImageView v = image_view(image, maxval, &keep);
        py::array_t<std::int8_t> out({v.height, v.width});
        std::int8_t* o = out.mutable_data();
        io::map_pixel_values(v, parse_mode(mode, negate, occupied_thresh, free_thresh), o);
        if (cells)
          for (py::ssize_t k = 0; k < out.size(); ++k) o[k] = io::ros_cell(o[k]);
        return out;
      },
      py::arg("image"), py::arg("maxval") = 255, py::arg("mode") = "trinary", py::arg("negate") = false,
      py::arg("occupied_thresh") = 0.65, py::arg("free_thresh") = 0.25, py::arg("cells") = false,
      "nav2 map_io's occupancy value (0..100, -1 unknown) of every pixel of an image (H, W) or (H, W, C), "
      "image row order (no flip); cells=True: our grid's values (0, 100, -1; nav2's 1..99 unknown).");
  m.def(
      "map_metadata",
      [](const std::string& yaml_path) {
        const io::MapMetadata meta = io::read_map_metadata(yaml_path);
        const char* kinds[] = {"trinary", "scale", "raw"};
        py::dict d;
        d["image"] = meta.image;
        d["resolution"] = meta.resolution;
        d["origin"] = meta.origin;
        d["mode"] = kinds[static_cast<int>(meta.mode.kind)];
        d["negate"] = meta.mode.negate;
        d["occupied_thresh"] = meta.mode.occupied_thresh;
        d["free_thresh"] = meta.mode.free_thresh;
        return d;
      },
      py::arg("yaml_path"), "A map YAML's checked metadata: image (resolved), resolution, origin (x, y), mode, "
      "negate, occupied_thresh, free_thresh.");
  m.def(
      "map_image_path", [](const std::string& yaml_path) { return io::read_map_metadata(yaml_path).image; },
      py::arg("yaml_path"), "The image file a map YAML names (checked metadata; resolved against its folder).");
  m.def(
      "grid_from_ros_data",
      [](const py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>& data, int width, int height,
         double resolution, ArrayLike origin, int occupied, int free) {
        if (data.ndim() != 1) throw py::value_error("data must be a flat array of width x height values");
        const std::vector<int> values(data.data(), data.data() + data.size());
        return io::grid_from_ros(values, width, height, resolution, to_pose(origin, "origin"), {occupied, free});
      },
      py::arg("data"), py::arg("width"), py::arg("height"), py::arg("resolution"), py::arg("origin"),
      py::arg("occupied_threshold") = 100, py::arg("free_threshold") = 0,
      "A nav_msgs/OccupancyGrid's flat row-major data (-1, 0..100; row 0 at the origin) as an OccupancyGrid: "
      "v >= occupied_threshold -> 100, 0 <= v <= free_threshold -> 0, else -1.");
}

}  // namespace hyperspring::bindings
