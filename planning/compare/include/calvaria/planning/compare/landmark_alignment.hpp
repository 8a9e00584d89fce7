#pragma once
// Landmark pairs that place A near B before ICP refines it: three or more points picked on each (a
// nasion, both porions, ...), as a CSV of pairs or as two 3D Slicer markup files.

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "calvaria/planning/compare/rigid_motion.hpp"

namespace calvaria {

struct LandmarkPairs {
  Eigen::MatrixX3d onA, onB;  // row i of each is the same anatomical point, mm, patient LPS
};

// The rigid motion that best takes the points on A onto those on B (least squares, Kabsch/Umeyama
// without scale). Throws Error for fewer than three pairs, or points on one line (the rotation about
// it is then free).
RigidMotion alignLandmarks(const LandmarkPairs& pairs);

// Root mean square of the distances between the moved A points and their partners on B, mm.
double landmarkRmsMm(const LandmarkPairs& pairs, const RigidMotion& motion);

// A CSV with one pair per line: ax,ay,az,bx,by,bz (mm, LPS); a first line of column names and lines
// starting with # are read past. Throws FileError naming the file and the line.
LandmarkPairs readLandmarkCsv(const std::filesystem::path& file);

// Two 3D Slicer markup files (.mrk.json), the same points in the same order on A and on B; RAS
// coordinates are turned into LPS. Throws FileError naming the file.
LandmarkPairs readSlicerLandmarks(const std::filesystem::path& onA, const std::filesystem::path& onB);

// As a command line gives them: PAIRS.csv, or A.mrk.json,B.mrk.json.
LandmarkPairs readLandmarks(const std::string& argument);

}  // namespace calvaria
