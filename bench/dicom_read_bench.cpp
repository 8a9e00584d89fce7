// How fast a hospital-sized DICOM series is read, and how much memory it takes.
//   dicom_read_bench [FOLDER]
// Writes the bundled head CT, resampled to 512 x 512 x 300 (uncompressed int16, as most archives
// export), into FOLDER (default: a temporary folder, removed afterwards) with GDCM, then reads it in a
// child process three times and prints the times and the child's peak memory against the voxel bytes.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "calvaria/planning/io/volume_io.hpp"
#include "dicom_series_writer.hpp"

namespace fs = std::filesystem;
using namespace calvaria;

int main(int argc, char** argv) {
  const bool keep = argc > 1;
  const fs::path folder = keep ? fs::path(argv[1]) : fs::temp_directory_path() / ("calvaria_dicom_bench_" + std::to_string(::getpid()));
  if (!fs::exists(folder)) {
    Volume ct = readVolume(fs::path(CALVARIA_ASSETS) / "ct" / "headsq.mhd");
    ct = test::resampled(ct, {512, 512, 300});
    test::DicomWriteOptions options;
    options.rescaleIntercept = 0.0;  // headsq is stored as HU + 1024 already: write it as it is
    options.shuffledNames = true;
    const auto start = std::chrono::steady_clock::now();
    const auto files = test::writeDicomSeries(ct, folder, options);
    std::printf("wrote %zu slices of 512 x 512 in %.2f s\n", files.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  // Read in a child, so that its peak memory is the reader's alone.
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0) {
    for (int run = 0; run < 3; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const Volume volume = readVolume(folder);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("read %d x %d x %d (%s, %.0f MB of voxels) in %.3f s\n", volume.size[0], volume.size[1], volume.size[2],
                  scalarTypeName(volume.type).c_str(), volume.data.size() / 1e6, seconds);
    }
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  const double voxelBytes = 512.0 * 512.0 * 300.0 * 2.0;
  std::printf("reader's peak memory %.0f MB = %.2f x the voxel bytes (%.0f MB)\n", usage.ru_maxrss / 1024.0,
              usage.ru_maxrss * 1024.0 / voxelBytes, voxelBytes / 1e6);
  if (!keep) fs::remove_all(folder);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}
