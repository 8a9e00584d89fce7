#pragma once
// The `calvaria` subcommands. Each registers itself on the CLI11 app and runs when chosen; they only
// wire the planning core to the command line.

#include <CLI/CLI.hpp>

namespace calvaria::app {

void addInfoCommand(CLI::App& app);
void addConvertCommand(CLI::App& app);
void addConvertVolumeCommand(CLI::App& app);
void addMeshFromVolumeCommand(CLI::App& app);
void addOuterSurfaceCommand(CLI::App& app);
void addNewCommand(CLI::App& app);
void addDefectCommand(CLI::App& app);
void addCutCommand(CLI::App& app);
void addImplantCommand(CLI::App& app);
void addPlateCommand(CLI::App& app);
void addDieCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addPostopCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addVrCommand(CLI::App& app);

}  // namespace calvaria::app
