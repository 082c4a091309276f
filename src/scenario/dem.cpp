// Digital elevation models on disk (scenario format 1, terrain kind "file"):
// ESRI ASCII grids parsed here, GeoTIFF and every other raster through GDAL.
// Grid points are cell centres; row 0 of the Terrain is the southernmost row.
#include "evoprog/scenario/dem.hpp"

#include <cpl_error.h>
#include <gdal.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "evoprog/core/error.hpp"

namespace evoprog {

namespace {

// "<field>: '<path>': <what>", the form of every DEM error.
[[noreturn]] void fail(const std::string& field, const std::string& path, const std::string& what) {
  throw InputError(field + ": '" + path + "': " + what);
}

// "<field>: cannot open '<path>': <why>".
[[noreturn]] void fail_open(const std::string& field, const std::string& path, const std::string& why) {
  throw InputError(field + ": cannot open '" + path + "': " + why);
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string fmt_num(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(12);
  os << v;
  return os.str();
}

// Parses a whole token as a double (locale independent); nullopt if it is not one.
std::optional<double> parse_double(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (ptr != tok.data() + tok.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) {
    // Underflow is 0; a number too large for a double is non-finite (a no-data cell).
    const std::size_t e = tok.find_first_of("eE");
    if (e != std::string_view::npos && e + 1 < tok.size() && tok[e + 1] == '-') return 0.0;
    return std::numeric_limits<double>::infinity();
  }
  if (ec != std::errc()) return std::nullopt;
  return v;
}

// Rows in file order (row 0 = first stored) -> Terrain with the no-data rule
// applied. `north_first` tells whether the first stored row is the highest y.
Terrain build_terrain(const std::string& field, const std::string& path, double x0, double y0, double cell, int cols,
                      int rows, std::vector<double>& values, bool north_first, const std::optional<double>& nodata,
                      bool nodata_float32, bool pixel) {
  auto is_nodata = [&](double v) {
    if (!std::isfinite(v)) return true;
    if (!nodata) return false;
    if (v == *nodata) return true;
    // A float32 raster stores the no-data value rounded to float; GDAL reports
    // the tag's decimal text, which may differ from it in the last digits.
    return nodata_float32 && static_cast<float>(v) == static_cast<float>(*nodata);
  };
  double lowest = std::numeric_limits<double>::infinity();
  for (double v : values)
    if (!is_nodata(v)) lowest = std::min(lowest, v);
  if (!std::isfinite(lowest)) fail(field, path, "no valid height (every cell is no-data)");
  if (pixel) {
    // SPSO's pixel coordinates: rows in stored order, no-data and negative heights 0.
    for (double& v : values) v = is_nodata(v) || v < 0 ? 0.0 : v;
    return Terrain(1.0, 1.0, 1.0, cols, rows, std::move(values));
  }
  std::vector<double> h(values.size());
  const auto c = static_cast<std::size_t>(cols);
  for (int r = 0; r < rows; ++r) {
    const int j = north_first ? rows - 1 - r : r;
    const double* src = values.data() + static_cast<std::size_t>(r) * c;
    double* dst = h.data() + static_cast<std::size_t>(j) * c;
    for (std::size_t i = 0; i < c; ++i) dst[i] = is_nodata(src[i]) ? lowest : src[i];
  }
  return Terrain(x0, y0, cell, cols, rows, std::move(h));
}

void check_size(const std::string& field, const std::string& path, long cols, long rows, std::size_t max_cells) {
  if (cols < 2 || rows < 2)
    fail(field, path, "fewer than 2x2 cells (" + std::to_string(cols) + " x " + std::to_string(rows) + ")");
  if (static_cast<double>(cols) * static_cast<double>(rows) > static_cast<double>(max_cells))
    fail(field, path,
         std::to_string(cols) + " x " + std::to_string(rows) + " cells, more than the " + std::to_string(max_cells) +
             " an elevation model may have");
}

// ESRI ASCII grid: a header of "key value" lines, then nrows rows of ncols
// values, the first row being the northernmost.
Terrain load_ascii_grid(const std::string& path, const std::string& field, bool pixel, std::size_t max_cells) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_open(field, path, std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) fail(field, path, "read error");
  const std::string text = buf.str();

  std::optional<double> ncols, nrows, cellsize, dx, dy, nodata, xll, yll;
  bool x_center = false, y_center = false;
  std::size_t pos = 0;
  int line_no = 0;
  // Header: lines whose first token is a known key; the first line starting
  // with a number begins the data.
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    std::string_view line(text.data() + pos, eol - pos);
    ++line_no;
    std::istringstream ls{std::string(line)};
    std::string key, val, extra;
    if (!(ls >> key)) {  // blank line
      pos = eol + 1;
      continue;
    }
    if (parse_double(key)) break;
    const std::string k = lower(key);
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (!(ls >> val)) fail(field, path, where + "malformed header: '" + key + "' has no value");
    if (ls >> extra) fail(field, path, where + "malformed header: '" + std::string(line) + "'");
    const auto v = parse_double(val);
    if (!v || !std::isfinite(*v))
      fail(field, path, where + "malformed header: " + key + " '" + val + "' is not a number");
    if (k == "ncols") {
      ncols = v;
    } else if (k == "nrows") {
      nrows = v;
    } else if (k == "xllcorner" || k == "xllcenter") {
      xll = v;
      x_center = k == "xllcenter";
    } else if (k == "yllcorner" || k == "yllcenter") {
      yll = v;
      y_center = k == "yllcenter";
    } else if (k == "cellsize") {
      cellsize = v;
    } else if (k == "dx") {
      dx = v;
    } else if (k == "dy") {
      dy = v;
    } else if (k == "nodata_value") {
      nodata = v;
    } else {
      fail(field, path, where + "malformed header: unknown key '" + key + "'");
    }
    pos = eol + 1;
  }
  if (!cellsize && dx && dy) {
    if (*dx != *dy) fail(field, path, "non-square cells (dx " + fmt_num(*dx) + ", dy " + fmt_num(*dy) + ")");
    cellsize = dx;
  }
  const char* missing = !ncols      ? "ncols"
                        : !nrows    ? "nrows"
                        : !xll      ? "xllcorner"
                        : !yll      ? "yllcorner"
                        : !cellsize ? "cellsize"
                                    : nullptr;
  if (missing) fail(field, path, std::string("malformed header: missing ") + missing);
  // Whole numbers in [1, 1e8] before any conversion to an integer (a huge or
  // negative count does not fit a long; found by fuzz_ascii_grid).
  for (const auto& [name, n] : {std::pair{"ncols", *ncols}, std::pair{"nrows", *nrows}})
    if (n != std::floor(n) || n < 1 || n > 1e8)
      fail(field, path,
           std::string("malformed header: ") + name + " " + fmt_num(n) + " must be a whole number from 1 to 100000000");
  if (!(*cellsize > 0)) fail(field, path, "malformed header: cellsize " + fmt_num(*cellsize) + " is not positive");
  const long cols = static_cast<long>(*ncols), rows = static_cast<long>(*nrows);
  check_size(field, path, cols, rows, max_cells);

  const std::size_t expected = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  std::vector<double> values;
  values.reserve(std::min(expected, text.size() / 2 + 1));
  std::size_t i = pos;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    std::size_t e = i;
    while (e < text.size() && !std::isspace(static_cast<unsigned char>(text[e]))) ++e;
    const std::string_view tok(text.data() + i, e - i);
    const auto v = parse_double(tok);
    if (!v) {
      const std::size_t n = values.size();
      fail(field, path,
           "value " + std::to_string(n + 1) + " (data row " + std::to_string(n / static_cast<std::size_t>(cols) + 1) +
               ") '" + std::string(tok) + "' is not a number");
    }
    values.push_back(*v);
    i = e;
  }
  if (values.size() != expected)
    fail(field, path,
         "wrong number of values: expected ncols*nrows = " + std::to_string(expected) + ", found " +
             std::to_string(values.size()));

  const double x0 = x_center ? *xll : *xll + 0.5 * *cellsize;
  const double y0 = y_center ? *yll : *yll + 0.5 * *cellsize;
  return build_terrain(field, path, x0, y0, *cellsize, static_cast<int>(cols), static_cast<int>(rows), values, true,
                       nodata, false, pixel);
}

// Routes GDAL's messages away from stderr for the calling thread while alive.
struct QuietGdal {
  QuietGdal() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdal() { CPLPopErrorHandler(); }
  QuietGdal(const QuietGdal&) = delete;
  QuietGdal& operator=(const QuietGdal&) = delete;
};

// Closes a GDAL dataset on scope exit.
struct DatasetCloser {
  GDALDatasetH ds;
  ~DatasetCloser() {
    if (ds) GDALClose(ds);
  }
};

// `path` ends in `ext` (lower case, with its dot), whatever the case of the path.
bool has_extension(const std::string& path, std::string_view ext) {
  return path.size() >= ext.size() && lower(std::string_view(path).substr(path.size() - ext.size())) == ext;
}

std::string gdal_message(const char* fallback) {
  const char* m = CPLGetLastErrorMsg();
  return (m && *m) ? std::string(m) : std::string(fallback);
}

// GeoTIFF and anything else GDAL reads as a raster: band 1 as float64.
Terrain load_gdal(const std::string& path, const std::string& field, bool pixel, std::size_t max_cells) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  QuietGdal quiet;
  // A .tif or .tiff file is read by GDAL's GeoTIFF driver only: a file of that
  // name in another format is refused instead of being probed by every driver
  // (docs/formats.md, "Terrain files"). Any other name: whatever GDAL reads.
  const char* const tiff_only[] = {"GTiff", nullptr};
  const bool tiff = has_extension(path, ".tif") || has_extension(path, ".tiff");
  GDALDatasetH ds = GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY | GDAL_OF_VERBOSE_ERROR,
                               tiff ? tiff_only : nullptr, nullptr, nullptr);
  if (!ds)
    fail_open(field, path,
              tiff ? "not a GeoTIFF (" + gdal_message("GDAL's GeoTIFF driver cannot read it") + ")"
                   : gdal_message("not a raster GDAL can read"));
  DatasetCloser closer{ds};

  const int cols = GDALGetRasterXSize(ds), rows = GDALGetRasterYSize(ds);
  const int bands = GDALGetRasterCount(ds);
  if (bands < 1) fail(field, path, "the raster has no band");
  if (bands > kMaxDemBands)
    fail(field, path,
         "the raster has " + std::to_string(bands) + " bands; an elevation model has one (at most " +
             std::to_string(kMaxDemBands) + " are accepted, band 1 is read)");
  check_size(field, path, cols, rows, max_cells);
  double gt[6] = {0, 1, 0, 0, 0, 1};
  // Without a geotransform GDAL's default (pixel coordinates) applies.
  if (GDALGetGeoTransform(ds, gt) != CE_None) {
    gt[0] = 0, gt[1] = 1, gt[2] = 0, gt[3] = 0, gt[4] = 0, gt[5] = 1;
  }
  for (double g : gt)
    if (!std::isfinite(g)) fail(field, path, "the geotransform holds a non-finite number");
  if (gt[2] != 0.0 || gt[4] != 0.0)
    fail(field, path, "rotated geotransform (terms " + fmt_num(gt[2]) + ", " + fmt_num(gt[4]) + ") is not supported");
  const double cell = std::abs(gt[1]);
  if (!(cell > 0) || std::abs(std::abs(gt[5]) - cell) > 1e-9 * cell)
    fail(field, path, "non-square pixels (" + fmt_num(gt[1]) + " x " + fmt_num(gt[5]) + ") are not supported");

  GDALRasterBandH band = GDALGetRasterBand(ds, 1);
  std::vector<double> values(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  if (GDALRasterIO(band, GF_Read, 0, 0, cols, rows, values.data(), cols, rows, GDT_Float64, 0, 0) != CE_None)
    fail(field, path, "cannot read band 1: " + gdal_message("read error"));
  int has_nodata = 0;
  const double nd = GDALGetRasterNoDataValue(band, &has_nodata);
  std::optional<double> nodata;
  if (has_nodata) nodata = nd;
  const bool float32 = GDALGetRasterDataType(band) == GDT_Float32;

  // A west-to-east pixel step is the norm; mirror the columns otherwise.
  if (gt[1] < 0 && !pixel) {
    for (int r = 0; r < rows; ++r) {
      auto first = values.begin() + static_cast<long>(r) * cols;
      std::reverse(first, first + cols);
    }
  }
  // Cell centres: the westernmost column's centre and the southernmost row's.
  const double x_west = gt[1] > 0 ? gt[0] : gt[0] + cols * gt[1];
  const double x0 = x_west + 0.5 * cell;
  const bool north_first = gt[5] < 0;
  const double y_south = north_first ? gt[3] + rows * gt[5] : gt[3];
  const double y0 = y_south + 0.5 * cell;
  return build_terrain(field, path, x0, y0, cell, cols, rows, values, north_first, nodata, float32, pixel);
}

}  // namespace

Terrain load_dem(const std::string& path, const std::string& field, bool pixel, std::size_t max_cells) {
  {
    // One check for every format, so that a missing file reads the same.
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail_open(field, path, std::strerror(errno));
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail_open(field, path, "is a directory");
    // A pipe or a device (/dev/stdin, /dev/zero) could block or never end.
    if (!std::filesystem::is_regular_file(path, ec)) fail_open(field, path, "not a regular file");
  }
  if (has_extension(path, ".asc")) return load_ascii_grid(path, field, pixel, max_cells);
  return load_gdal(path, field, pixel, max_cells);
}

}  // namespace evoprog
