#pragma once
// Where on each side of a heap the straight slope is fitted, found from the profile itself:
// the candidate criteria for "the tails ignored", each with a default parameter pair and the
// neighbouring pairs whose spread is the result's window sensitivity. docs/ANALYSIS.md
// describes them; docs/STUDY.md compares them on the study's runs.
#include <string>
#include <vector>

#include "analysis/repose_angle.hpp"

namespace sandpile {

enum class AngleMethod {
  height_fraction,  // points between a and b times the side's height (a fixed fraction)
  apex_distance,    // from a d off the plate edge to b d short of the side's highest point
  foot_layer,       // from the end of the level foot (least-squares break, shifted by a d) to apex - b d
  slope_run,        // the contiguous run where the local slope is >= a x the fitted slope (local fit over b d)
};

// The default criterion: the one with the smallest seed-to-seed spread relative to the trends
// of the study (data/study/angle_methods.csv, docs/STUDY.md), not the one nearest any paper.
constexpr AngleMethod kDefaultAngleMethod = AngleMethod::foot_layer;

struct MethodParameters {
  double a = 0.0, b = 0.0;
};

const std::vector<AngleMethod>& all_angle_methods();
std::string method_name(AngleMethod method);
// Throws std::invalid_argument naming the choices for an unknown name.
AngleMethod method_from_name(const std::string& name);
std::string describe(AngleMethod method, const MethodParameters& p);
MethodParameters default_parameters(AngleMethod method);
// The default and its neighbours (3 x 3 around it): what "window sensitivity" varies.
std::vector<MethodParameters> sensitivity_parameters(AngleMethod method);

// The index range [first, last) of one side's points (ordered by distance from the edge) that
// the criterion keeps; empty when it finds no slope.
struct PointRange {
  std::size_t first = 0, last = 0;
  std::size_t size() const { return last > first ? last - first : 0; }
};
PointRange fit_range(const std::vector<ProfilePoint>& side, AngleMethod method, const MethodParameters& p,
                     double diameter);

// Both sides fitted over their own ranges, combined as repose_angle does.
AngleResult measure_angle(const SurfaceProfile& profile, AngleMethod method, const MethodParameters& p,
                          double diameter);

struct MeasuredAngle {
  AngleMethod method{};
  AngleResult result;                 // with the default parameters
  double sensitivity_range_degrees = 0.0;  // max - min of the mean angle over sensitivity_parameters
  double sensitivity_range_left = 0.0, sensitivity_range_right = 0.0;
  std::vector<std::pair<MethodParameters, AngleResult>> variants;
};
MeasuredAngle measure_with_sensitivity(const SurfaceProfile& profile, AngleMethod method, double diameter);

}  // namespace sandpile
