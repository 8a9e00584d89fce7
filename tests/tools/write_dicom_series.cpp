// write_dicom_series VOLUME FOLDER [options]: a volume as a DICOM CT series, for the command-line tests
// and for trying Calvaria on a scan without a hospital's archive. Values are written as HU; a volume
// stored as HU + 1024 (the bundled headsq.mhd) is shifted with --hu-offset 1024.
//   --uid UID --description TEXT --top-first --shuffle --skip K --skew K --resize K --tilt DEG --jpeg --implicit
//   --size NX NY NZ (resampled first)  --hu-offset N  --prefix NAME
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "calvaria/planning/io/volume_io.hpp"
#include "dicom_series_writer.hpp"

int main(int argc, char** argv) {
  using namespace calvaria;
  if (argc < 3) {
    std::fprintf(stderr, "usage: write_dicom_series VOLUME FOLDER [options]\n");
    return 2;
  }
  try {
    Volume volume = readVolume(argv[1]);
    test::DicomWriteOptions options;
    double offset = 0.0;
    std::array<int, 3> size{0, 0, 0};
    for (int a = 3; a < argc; ++a) {
      const std::string flag = argv[a];
      const auto next = [&]() -> const char* {
        if (a + 1 >= argc) throw std::runtime_error(flag + " needs a value");
        return argv[++a];
      };
      if (flag == "--uid") options.seriesUid = next();
      else if (flag == "--description") options.description = next();
      else if (flag == "--top-first") options.topSliceFirst = true;
      else if (flag == "--shuffle") options.shuffledNames = true;
      else if (flag == "--skip") options.skipSlice = std::atoi(next());
      else if (flag == "--skew") options.skewSlice = std::atoi(next());
      else if (flag == "--resize") options.resizeSlice = std::atoi(next());
      else if (flag == "--tilt") options.gantryTiltDegrees = std::atof(next());
      else if (flag == "--jpeg") options.jpegLossless = true;
      else if (flag == "--implicit") options.implicitVr = true;
      else if (flag == "--prefix") options.prefix = next();
      else if (flag == "--hu-offset") offset = std::atof(next());
      else if (flag == "--size") {
        for (int k = 0; k < 3; ++k) size[k] = std::atoi(next());
      } else
        throw std::runtime_error("unknown option " + flag);
    }
    if (size[0] > 0) volume = test::resampled(volume, size);
    if (offset != 0.0) {
      Volume shifted = convertedTo(volume, ScalarType::Float32);
      for (std::size_t v = 0; v < shifted.voxelCount(); ++v) {
        float x;
        std::memcpy(&x, shifted.data.data() + 4 * v, 4);
        x -= static_cast<float>(offset);
        std::memcpy(shifted.data.data() + 4 * v, &x, 4);
      }
      volume = shifted;
    }
    const auto files = test::writeDicomSeries(volume, argv[2], options);
    std::printf("%zu slices in %s\n", files.size(), argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_dicom_series: %s\n", e.what());
    return 2;
  }
  return 0;
}
