#pragma once
// DICOM: the series in a folder (or under a DICOMDIR, or beside one file of a series), and one series
// read as a volume in patient LPS, its values in Hounsfield units for a CT.
//
// Slices are ordered by their position (ImagePositionPatient) along the normal of their orientation
// (ImageOrientationPatient), never by file name or InstanceNumber; the slice spacing comes from those
// positions, not from SliceThickness. An oblique orientation is kept as the volume's direction matrix.
// A series that is not one regular grid is refused with what is wrong: a missing slice, uneven spacing
// (more than 1 % off), two slices at one position, mixed sizes or orientations, a gantry tilt, or a
// file among the slices that holds no image. GDCM reads and decodes the files.

#include <filesystem>
#include <string>
#include <vector>

#include "calvaria/planning/volume/volume.hpp"

namespace calvaria {

struct DicomSeries {
  std::string uid;          // SeriesInstanceUID
  std::string modality;     // CT, MR, SEG, ...
  std::string description;  // SeriesDescription, as the archive shows it
  std::string number;       // SeriesNumber
  int rows = 0, columns = 0;                // of the first slice
  std::vector<std::filesystem::path> files;  // one per slice, in no particular order
};

struct DicomFolder {
  std::filesystem::path root;       // the folder searched
  std::vector<DicomSeries> series;  // most slices first
  int otherFiles = 0;               // files that are not DICOM (ignored)
};

// The series under `path`: a folder (searched with its subfolders), a DICOMDIR (its folder), or one
// file of a series (its folder). Throws FileError when there is no DICOM image there.
DicomFolder scanDicomFolder(const std::filesystem::path& path);

// The series a reader takes from `folder` when none is named: the series of `path` when it is one file,
// else the CT series with the most slices, else the series with the most slices.
const DicomSeries& defaultDicomSeries(const DicomFolder& folder, const std::filesystem::path& path);

// One series as a volume. `seriesUid` empty: the default series above. Throws FileError naming the
// series and what is wrong.
Volume readDicomSeries(const std::filesystem::path& path, const std::string& seriesUid = {});
Volume readDicomSeries(const DicomSeries& series);

// Whether `path` names DICOM input: a folder, a DICOMDIR, a .dcm/.ima file, or a file with the DICOM
// preamble (many archives write names without an extension).
bool isDicomPath(const std::filesystem::path& path);

}  // namespace calvaria
