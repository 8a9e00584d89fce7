// calvaria: craniofacial surgery planning from the command line, the desktop and the headset.
// Exit status: 0 done, 2 bad input or usage (one line on stderr), 1 internal failure.

#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "calvaria/planning/common/error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "Calvaria plans craniofacial surgery: cut the skull with planes, place markers, move bone segments,\n"
      "and make what the operating room needs (cutting templates, implants, plates) with accuracy reports.\n"
      "Units are millimetres; coordinates are patient LPS (x to the left, y to the back, z up).",
      "calvaria"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "calvaria 0.1.0");
  spdlog::set_pattern("calvaria: %v");
  calvaria::app::addInfoCommand(app);
  calvaria::app::addConvertCommand(app);
  calvaria::app::addConvertVolumeCommand(app);
  calvaria::app::addMeshFromVolumeCommand(app);
  calvaria::app::addOuterSurfaceCommand(app);
  calvaria::app::addNewCommand(app);
  calvaria::app::addDefectCommand(app);
  calvaria::app::addCutCommand(app);
  calvaria::app::addImplantCommand(app);
  calvaria::app::addPlateCommand(app);
  calvaria::app::addDieCommand(app);
  calvaria::app::addCompareCommand(app);
  calvaria::app::addPostopCommand(app);
  calvaria::app::addRunCommand(app);
  calvaria::app::addDemoCommand(app);
  calvaria::app::addRenderCommand(app);
  calvaria::app::addViewCommand(app);
  calvaria::app::addVrCommand(app);
  try {
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const calvaria::Error& e) {
    std::fprintf(stderr, "calvaria: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calvaria: internal error: %s\n", e.what());
    return 1;
  }
}
