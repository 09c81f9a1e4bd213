// ROS map_server maps: PGM (P5/P2) reading and the map YAML (pixel rules: map_rules.cpp).
#include "hyperspring/io/map_io.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/validation.hpp"
#include "io/yaml_limits.hpp"
#include "io/yaml_reader.hpp"

namespace hyperspring::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) { throw std::invalid_argument(path + ": " + what); }

// Throws MapFileNotFound for a missing file and invalid_argument for one that exists but is
// not a regular file (a FIFO, a device such as /dev/zero, a folder): reading those would block
// or never end. `what` names the file's role ("PGM file", "map YAML").
void require_regular(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw MapFileNotFound(path + ": " + what + " does not exist");
  if (fs::is_regular_file(st)) return;
  const char* kind = fs::is_directory(st) ? "a folder" : fs::is_fifo(st) ? "a FIFO"
                     : fs::is_character_file(st) || fs::is_block_file(st) ? "a device" : "a special file";
  bad(path, what + " is not a regular file (" + kind + ")");
}

// Map origins and resolutions beyond these are refused by their own key (SI units).
constexpr double kMaxMapResolution = 1000.0;  // [m / cell]
constexpr double kMaxMapOrigin = 1e7;         // [m], per coordinate

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapFileNotFound(path + ": cannot open the file");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The next header token after `*i` (whitespace and # comments skipped).
std::string pgm_token(const std::string& data, std::size_t* i, const std::string& path) {
  const std::size_t n = data.size();
  for (;;) {
    while (*i < n && std::isspace(static_cast<unsigned char>(data[*i]))) ++*i;
    if (*i < n && data[*i] == '#') {
      while (*i < n && data[*i] != '\n' && data[*i] != '\r') ++*i;
      continue;
    }
    break;
  }
  const std::size_t start = *i;
  while (*i < n && !std::isspace(static_cast<unsigned char>(data[*i])) && data[*i] != '#') ++*i;
  if (start == *i) bad(path, "truncated PGM header (expected width, height and maxval)");
  return data.substr(start, *i - start);
}

long long header_int(const std::string& token, const std::string& path) {
  if (token.empty() || token.size() > 9 || token.find_first_not_of("0123456789") != std::string::npos)
    bad(path, "PGM header values must be integers, got '" + token + "'");
  return std::stoll(token);
}

void read_samples(const std::string& data, std::size_t offset, bool binary, GreyImage* img, const std::string& path) {
  const std::size_t count = static_cast<std::size_t>(img->width) * static_cast<std::size_t>(img->height);
  img->pixels.resize(count);
  if (binary) {
    const std::size_t bytes = img->maxval > 255 ? 2 : 1;
    const std::size_t have = offset <= data.size() ? (data.size() - offset) / bytes : 0;
    if (have < count)
      bad(path, "PGM raster holds " + std::to_string(have) + " samples, expected " + std::to_string(img->width) + "x" +
                    std::to_string(img->height) + " = " + std::to_string(count));
    const auto* p = reinterpret_cast<const unsigned char*>(data.data() + offset);
    for (std::size_t k = 0; k < count; ++k)
      img->pixels[k] = bytes == 2 ? static_cast<std::uint16_t>(p[2 * k] << 8 | p[2 * k + 1]) : p[k];
  } else {
    std::size_t i = offset, k = 0;
    while (k < count) {
      while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
      if (i >= data.size()) break;
      const std::size_t start = i;
      while (i < data.size() && !std::isspace(static_cast<unsigned char>(data[i]))) ++i;
      const std::string w = data.substr(start, i - start);
      // netpbm allows comments only in the header: a '#' in the raster is an error, not a comment.
      if (w.size() > 6 || w.find_first_not_of("0123456789") != std::string::npos || std::stol(w) > img->maxval)
        bad(path, "ASCII PGM sample " + std::to_string(k) + " is '" + w.substr(0, 20) + "'; samples must be integers in 0.." +
                      std::to_string(img->maxval) + (w[0] == '#' ? " (comments are allowed only in the header)" : ""));
      img->pixels[k++] = static_cast<std::uint16_t>(std::stol(w));
    }
    if (k < count)
      bad(path, "ASCII PGM holds " + std::to_string(k) + " samples, expected " + std::to_string(img->width) + "x" +
                    std::to_string(img->height) + " = " + std::to_string(count));
  }
  for (std::uint16_t v : img->pixels)
    if (v > img->maxval) bad(path, "PGM samples must lie in 0.." + std::to_string(img->maxval) + ", got " + std::to_string(v));
}

}  // namespace

GreyImage read_pgm(const std::string& path) {
  require_regular(path, "PGM file");
  const std::string data = read_file(path);
  const std::string magic = data.substr(0, 2);
  if (magic != "P5" && magic != "P2") bad(path, "not a PGM image (magic must be P5 or P2, got '" + magic + "')");
  std::size_t i = 2;
  GreyImage img;
  const long long w = header_int(pgm_token(data, &i, path), path);
  const long long h = header_int(pgm_token(data, &i, path), path);
  const long long maxval = header_int(pgm_token(data, &i, path), path);
  if (w < 1 || h < 1) bad(path, "PGM width and height must be >= 1, got " + std::to_string(w) + "x" + std::to_string(h));
  try {
    check_map_size(w, h, "PGM image");
  } catch (const std::invalid_argument& e) {
    bad(path, e.what());
  }
  if (maxval < 1 || maxval > 65535) bad(path, "PGM maxval must be in 1..65535, got " + std::to_string(maxval));
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.maxval = static_cast<int>(maxval);
  // A comment right after maxval still belongs to the header (it ends at the line break).
  if (i < data.size() && data[i] == '#')
    while (i < data.size() && data[i] != '\n' && data[i] != '\r') ++i;
  // P5: exactly one whitespace byte separates the header from the raster.
  read_samples(data, magic == "P5" ? i + 1 : i, magic == "P5", &img, path);
  return img;
}

MapMetadata read_map_metadata(const std::string& yaml_path) {
  using detail::is_number;
  using detail::show;
  require_regular(yaml_path, "map YAML");
  YAML::Node meta;
  try {
    std::ifstream in(yaml_path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    meta = detail::load_bounded(text);
  } catch (const YAML::Exception& e) {
    bad(yaml_path, std::string("not valid YAML (") + e.what() + ")");
  } catch (const detail::YamlLimitExceeded& e) {
    bad(yaml_path, e.what());
  }
  if (!meta.IsMap()) bad(yaml_path, "expected a mapping of keys");
  const YAML::Node& m = meta;
  auto require = [&](const char* key) {
    if (!m[key]) bad(yaml_path, std::string("missing key '") + key + "'");
    return m[key];
  };
  auto finite = [&](const char* key) {
    const YAML::Node v = require(key);
    if (!is_number(v) || !std::isfinite(detail::as_double(v)))
      bad(yaml_path, std::string("key '") + key + "' must be a finite number, got " + show(v));
    return detail::as_double(v);
  };
  MapMetadata out;
  const YAML::Node image = require("image");
  if (!image.IsScalar() || detail::kind_of(image) != detail::ScalarKind::string || image.Scalar().empty())
    bad(yaml_path, "key 'image' must be a file name, got " + show(image));
  const fs::path img(image.Scalar());
  out.image = (img.is_absolute() ? img : fs::path(yaml_path).parent_path() / img).string();
  out.resolution = finite("resolution");
  if (!(out.resolution > 0.0)) bad(yaml_path, "key 'resolution' must be > 0, got " + show(m["resolution"]));
  if (!(out.resolution <= kMaxMapResolution))
    bad(yaml_path, "key 'resolution' must be <= 1000 m per cell, got " + show(m["resolution"]));
  const YAML::Node origin = require("origin");
  if (!origin.IsSequence() || origin.size() != 3 || !is_number(origin[0]) || !is_number(origin[1]) ||
      !is_number(origin[2]) || !std::isfinite(detail::as_double(origin[0])) ||
      !std::isfinite(detail::as_double(origin[1])) || !std::isfinite(detail::as_double(origin[2])))
    bad(yaml_path, "key 'origin' must be [x, y, yaw] of finite numbers, got " + show(origin));
  if (detail::as_double(origin[2]) != 0.0)
    bad(yaml_path, "key 'origin' has yaw " + show(origin[2]) + "; rotated maps are unsupported (yaw must be 0)");
  out.origin = Vector2d(detail::as_double(origin[0]), detail::as_double(origin[1]));
  if (!(std::abs(out.origin.x()) <= kMaxMapOrigin && std::abs(out.origin.y()) <= kMaxMapOrigin))
    bad(yaml_path, "key 'origin' must have |x|, |y| <= 1e7 m, got " + show(origin));
  const std::string mode = m["mode"] ? (m["mode"].IsScalar() ? m["mode"].Scalar() : show(m["mode"])) : "trinary";
  if (mode == "trinary") out.mode.kind = MapMode::Kind::trinary;
  else if (mode == "scale") out.mode.kind = MapMode::Kind::scale;
  else if (mode == "raw") out.mode.kind = MapMode::Kind::raw;
  else bad(yaml_path, "key 'mode' must be one of trinary, scale, raw, got " + show(m["mode"]));
  if (m["negate"]) {
    const YAML::Node n = m["negate"];
    if (detail::kind_of(n) != detail::ScalarKind::integer || (n.Scalar() != "0" && n.Scalar() != "1"))
      bad(yaml_path, "key 'negate' must be 0 or 1, got " + show(n));
    out.mode.negate = n.Scalar() == "1";
  }
  if (out.mode.kind != MapMode::Kind::raw) {
    out.mode.occupied_thresh = finite("occupied_thresh");
    out.mode.free_thresh = finite("free_thresh");
    if (!(out.mode.occupied_thresh >= 0.0 && out.mode.occupied_thresh <= 1.0))
      bad(yaml_path, "key 'occupied_thresh' must be in [0, 1], got " + show(m["occupied_thresh"]));
    if (!(out.mode.free_thresh >= 0.0 && out.mode.free_thresh <= out.mode.occupied_thresh))
      bad(yaml_path, "key 'free_thresh' must be in [0, occupied_thresh = " + show(m["occupied_thresh"]) + "], got " +
                         show(m["free_thresh"]));
  }
  return out;
}

OccupancyGrid load_ros_map(const std::string& yaml_path) {
  const MapMetadata meta = read_map_metadata(yaml_path);
  try {
    require_regular(meta.image, "image file");
  } catch (const MapFileNotFound&) {
    throw MapFileNotFound(yaml_path + ": image file '" + meta.image + "' (key 'image') does not exist");
  } catch (const std::invalid_argument& e) {
    bad(yaml_path, std::string("key 'image': ") + e.what());
  }
  std::string ext = fs::path(meta.image).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".pgm")
    bad(yaml_path, "image '" + meta.image + "' is not a PGM; the C++ reader reads PGM (P5/P2) only "
                   "(hyperspring.maps.load_ros_map reads PNG and other images through Pillow)");
  return grid_from_image(read_pgm(meta.image), meta.mode, meta.resolution, meta.origin);
}

}  // namespace hyperspring::io
