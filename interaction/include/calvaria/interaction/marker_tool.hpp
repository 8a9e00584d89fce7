#pragma once
// Places the implant paper's four marker kinds (edge or surface, for the implant's outside or
// inside) on the surface under the pointer, drags a marker along the surface, and deletes one
// (Ctrl+click). Markers belong to the plan's implant design: the first implant_design entity, or
// the one the tool is given. Each placement, drag and deletion is one undo step; a marker keeps its
// id through drags.

#include <optional>
#include <string>

#include "calvaria/interaction/tool.hpp"
#include "calvaria/planning/implant/implant_marker.hpp"

namespace calvaria::interaction {

class MarkerTool : public Tool {
 public:
  MarkerTool(MarkerKind kind, MarkerSide side, std::string design = {});
  std::string_view name() const override { return "markers"; }
  void handle(const PointerEvent& event, ToolContext& context) override;
  void cancel(ToolContext& context) override;

  MarkerKind kind() const { return kind_; }
  MarkerSide side() const { return side_; }
  bool dragging() const { return grabbed_.has_value(); }

 private:
  // Where a marker of this kind may lie: edge markers on the bone, surface markers on the bone or on
  // the template surface inside the defect (the implant preview puts it in the index).
  LayerMask surfaceLayers() const { return kind_ == MarkerKind::Surface ? layer::kBone | layer::kTemplate : layer::kBone; }
  // The implant design markers go to (empty when the plan has none).
  std::string designOf(const Plan& plan) const;
  void press(const PointerEvent& event, ToolContext& context);
  void drag(const PointerEvent& event, ToolContext& context);

  MarkerKind kind_;
  MarkerSide side_;
  std::string design_;
  std::optional<MarkerRef> grabbed_;
  bool moved_ = false;
};

}  // namespace calvaria::interaction
