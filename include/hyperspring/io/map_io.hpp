// ROS map_server maps (a YAML metadata file plus a PGM image) read into an
// OccupancyGrid, following nav2_map_server's map_io semantics: a pixel v of
// maxval has occupancy p = (maxval − v)/maxval (v/maxval with `negate: 1`);
// trinary and scale: p ≥ occupied_thresh → occupied (100), p ≤ free_thresh →
// free (0), else unknown (−1); raw: the pixel value itself (0 and 100 kept,
// anything else unknown: our grid holds only 0/100/−1, so scale's and raw's
// intermediate values 1..99 become unknown). Image row 0 is the top (largest y),
// grid row 0 the lowest y, so rows are flipped. Only PGM (P5 binary, 8 or 16-bit
// big-endian, and P2 ASCII) is read here; other images (PNG) are read by the
// Python package (hyperspring.maps.load_ros_map, through Pillow).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hyperspring/planning/occupancy_grid.hpp"

namespace hyperspring::io {

/// Thrown when the map YAML or its image file does not exist (Python: FileNotFoundError).
class MapFileNotFound : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A grey image, row 0 the top row.
struct GreyImage {
  int width = 0;
  int height = 0;
  int maxval = 255;                    ///< 1..65535
  std::vector<std::uint16_t> pixels;   ///< height·width samples in 0..maxval, row-major
};

/// Reads a P5 or P2 PGM. Throws std::invalid_argument naming the file and what is wrong
/// (not a PGM, truncated header or raster, bad sizes, samples above maxval); MapFileNotFound
/// if it does not exist.
GreyImage read_pgm(const std::string& path);

/// How pixels become cells (the map YAML's keys other than image, resolution and origin).
struct MapMode {
  enum class Kind { trinary, scale, raw };
  Kind kind = Kind::trinary;
  bool negate = false;
  double occupied_thresh = 0.65;  ///< in [0, 1]; trinary and scale only
  double free_thresh = 0.25;      ///< in [0, occupied_thresh]
};

/// Cells of an image under `mode`, rows flipped (row 0 = the image's bottom row).
OccupancyGrid grid_from_image(const GreyImage& image, const MapMode& mode, double resolution, const Vector2d& origin);

/// The metadata of a map YAML: image path (resolved against the YAML's folder), resolution,
/// origin (yaw must be 0), mode. Throws std::invalid_argument "<yaml>: missing key 'image'" etc.
struct MapMetadata {
  std::string image;
  double resolution = 0.05;
  Vector2d origin = Vector2d::Zero();
  MapMode mode;
};
MapMetadata read_map_metadata(const std::string& yaml_path);

/// read_map_metadata + read_pgm + grid_from_image. A non-PGM image raises std::invalid_argument
/// saying that only PGM is read in C++ (use hyperspring.maps.load_ros_map from Python for PNG).
OccupancyGrid load_ros_map(const std::string& yaml_path);

}  // namespace hyperspring::io
