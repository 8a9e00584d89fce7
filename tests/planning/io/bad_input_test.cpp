// Every file of the bad-input corpus (tests/data/bad, listed in EXPECTED.tsv) is rejected with a
// calvaria::Error whose one-line message names the file and says what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "calvaria/planning/common/error.hpp"
#include "calvaria/planning/io/mesh_io.hpp"
#include "calvaria/planning/io/volume_io.hpp"
#include "calvaria/planning/plan/plan_file.hpp"

namespace calvaria {
namespace {

namespace fs = std::filesystem;

struct BadFile {
  std::string name;
  std::string phrase;
};

std::vector<BadFile> corpus() {
  std::vector<BadFile> files;
  std::ifstream in(fs::path(CALVARIA_TEST_DATA) / "bad" / "EXPECTED.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    files.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return files;
}

void load(const fs::path& path) {
  const std::string e = path.extension().string();
  if (e == ".json") loadPlan(path);
  else if (e == ".nrrd" || e == ".mhd") readVolume(path);
  else readMesh(path);
}

TEST(BadInput, CorpusIsComplete) {
  // One case for each reader problem the foundation names; the list grows with each reader.
  EXPECT_GE(corpus().size(), 30u);
}

TEST(BadInput, EveryFileGivesOneLineThatNamesItAndTheProblem) {
  for (const BadFile& file : corpus()) {
    const fs::path path = fs::path(CALVARIA_TEST_DATA) / "bad" / file.name;
    try {
      load(path);
      ADD_FAILURE() << file.name << ": accepted";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << file.name << ": " << message;
      EXPECT_NE(message.find(file.phrase), std::string::npos) << file.name << ": " << message;
      // The message names the file at fault (a .mhd may name its data file instead).
      const std::string stem = fs::path(file.name).stem().string();
      EXPECT_TRUE(message.find(stem) != std::string::npos || message.find("nowhere.raw") != std::string::npos)
          << file.name << ": " << message;
    }
  }
}

}  // namespace
}  // namespace calvaria
