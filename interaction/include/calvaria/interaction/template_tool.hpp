#pragma once
// Lays out a strip cutting template on a bone segment (template paper, figure 2b–d). The first click
// picks the segment and the first point of the main cutting plane; each further click on it adds a
// main point, and from the second on the plan holds the template (a strip_template entity and the
// product that prints it), so that the viewer draws its strips as they follow the clicks. Finishing
// (Enter) turns to the vertical strips: each click on the main curve adds one. Finishing again ends
// the layout. Every click is one undo step. Points are kept where the segment lies before it is
// moved, however the plan moves it.

#include <optional>
#include <string>

#include "calvaria/interaction/tool.hpp"

namespace calvaria::interaction {

enum class TemplateStage { Segment, MainPoints, CrossPoints };

class TemplateTool : public Tool {
 public:
  TemplateTool();
  std::string_view name() const override { return "strip template"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;
  // Enter: from the main points on to the vertical strips, then done.
  std::optional<std::string> finish(ToolContext& context) override;
  TemplateStage stage() const { return stage_; }
  const std::string& templateId() const { return template_; }
  // The first main point in the world, until the second one makes the template.
  std::optional<Eigen::Vector3d> firstPoint(const ToolContext& context) const;
  CollectedPoints collectedPoints(const ToolContext& context) const override;

 private:
  void start(const PickResult& hit, ToolContext& context);
  void addTemplate(const Eigen::Vector3d& second, ToolContext& context);
  void addPoint(const Eigen::Vector3d& point, ToolContext& context);

  TemplateStage stage_ = TemplateStage::Segment;
  ObjectId object_ = 0;
  std::optional<Eigen::Vector3d> first_;  // on the segment as the cut left it
  std::string template_;
};

// The file name a new template's printout gets: template_<segment name>.pdf in lower case with
// underscores, numbered when another product writes it already.
std::string templateFileName(const Plan& plan, const std::string& segmentName);

}  // namespace calvaria::interaction
