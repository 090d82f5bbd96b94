#pragma once
// Rotated boxes in a bird's-eye view and their exact overlap: the one geometry that
// the detection head (NMS), the late-fusion baseline and the scorer (AP) all share.
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim {

// A box in the BEV plane plus its vertical extent; yaw counter-clockwise from +x.
struct BevBox {
  double x_m = 0, y_m = 0, z_m = 0;  // centre (z: box centre height)
  double length_m = 0, width_m = 0, height_m = 0;
  double yaw_rad = 0;
  double score = 1.0;
};

// A world-frame vehicle box in a sensor's frame (the ground-truth box of a scorer or a
// trainer): centre and yaw relative to the sensor, z of the box centre above it.
BevBox to_sensor_box(const VehicleBox& v, const Pose& sensor);

// Corners counter-clockwise.
std::vector<Vec2> bev_corners(const BevBox& b);

// Area of the intersection of two convex polygons given counter-clockwise
// (Sutherland-Hodgman clipping, exact up to floating point).
double convex_intersection_area(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

double polygon_area(const std::vector<Vec2>& pts);  // signed, CCW positive

// BEV IoU of two rotated boxes (2D: height ignored, as in OPV2V's evaluation).
double bev_iou(const BevBox& a, const BevBox& b);

// Greedy rotated NMS: keeps boxes in descending score, dropping any whose BEV IoU
// with a kept box exceeds iou_threshold. Returns indices into `boxes`.
std::vector<int> rotated_nms(const std::vector<BevBox>& boxes, double iou_threshold);

}  // namespace coopsim
