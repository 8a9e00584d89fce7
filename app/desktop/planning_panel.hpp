#pragma once
// The editing panel of `calvaria view PLAN` (Dear ImGui): the tool palette with its keys, the plan's
// entities to select from, the selection's properties with numeric fields (move a segment by
// numbers, move or tilt a cutting plane, delete a marker, cut along a plane or a path), the undo
// history (a click on a step goes back or forward to it), and the button that makes the plan's
// products in the background.

#include "calvaria/interaction/editing_session.hpp"
#include "editing_controls.hpp"
#include "product_maker.hpp"

namespace calvaria::app {

struct PlanningPanelState {
  Eigen::Vector3f moveBy = Eigen::Vector3f::Zero();    // mm
  Eigen::Vector3f turnBy = Eigen::Vector3f::Zero();    // degrees about x, y, z
  float planeOffset = 0.0f, planeTiltFirst = 0.0f, planeTiltSecond = 0.0f;  // mm, degrees
  ProductMaker products;
};

// Between ImGui::NewFrame() and ImGui::Render().
void drawPlanningPanel(EditingControls& controls, interaction::EditingSession& session, PlanningPanelState& state, float width);

}  // namespace calvaria::app
