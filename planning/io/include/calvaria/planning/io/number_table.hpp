#pragma once
// Text files of numbers, one record per line, as scanners and spreadsheets write them: point clouds
// (x y z), landmark pairs (ax,ay,az,bx,by,bz). Columns are split by commas, semicolons, tabs or spaces.

#include <filesystem>
#include <vector>

namespace calvaria {

// The rows of numbers; blank lines and lines starting with # or // are read past, and so is a first
// line that is not numbers (column names). Throws FileError naming the file and line for a row with
// fewer than `columns` numbers, a word among the numbers, or a non-finite value; only the first
// `columns` numbers of a row are kept.
std::vector<std::vector<double>> readNumberTable(const std::filesystem::path& file, std::size_t columns);

}  // namespace calvaria
