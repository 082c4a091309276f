#pragma once
// Digital elevation models on disk: ESRI ASCII grid (.asc) and GeoTIFF (GDAL).
#include <cstddef>
#include <string>

#include "evoprog/scenario/terrain.hpp"

namespace evoprog {

/// The most cells an elevation model may have (docs/formats.md, "Limits"): 2^25, 256 MiB of heights.
inline constexpr std::size_t kMaxDemCells = std::size_t{1} << 25;
/// At most this many bands in a raster read through GDAL (a DEM has one; band 1
/// is read). A pixel-interleaved file of thousands of bands makes GDAL read
/// every band's samples with band 1 (found by fuzz_geotiff: 61 441 bands, over 2 GiB).
inline constexpr int kMaxDemBands = 16;

/// Reads a DEM into a Terrain. Grid points are the cell centres as the file
/// states them (origin and cell size in the file's units); rows are reordered so
/// that row 0 is the lowest y. No-data cells take the lowest valid height.
/// Throws InputError naming `field` (e.g. "scenario.json: terrain.path") and the file.
/// `pixel`: SPSO's pixel coordinates instead (x = column 1..cols, y = row
/// 1..rows in stored order, spacing 1; no-data and negative heights 0).
/// `max_cells`: a raster of more cells is refused before its heights are read
/// (kMaxDemCells; the GeoTIFF fuzzer lowers it, docs/robustness.md).
Terrain load_dem(const std::string& path, const std::string& field, bool pixel = false,
                 std::size_t max_cells = kMaxDemCells);

}  // namespace evoprog
