// psfc::eval: the simulator of the PSFC toolkit (SPEC §2): a MagellanPro disc robot with
// unicycle kinematics, a 16-sonar ring ray cast exactly (sector table + uniform grid, equal to
// brute force to the last bit), and collisions.
//
//   #include <psfc/eval/eval.hpp>
//   using namespace psfc::eval;
//   const std::vector<Segment> walls = {{{2.0, 0.0}, {2.0, 6.0}}};
//   const FieldGeometry field = make_field_geometry(10.0, 10.0, walls);   // + 4 outer walls
//   const RobotParams robot;                       // SPEC §2 defaults
//   const SonarRing sonars(robot);                 // the sonars the controller reads
//   Pose pose{1.0, 1.0, 0.0};
//   SonarReadings ranges = sonars.read(field, pose);   // ranges[0] == 0.8 (wall 0.8 m ahead of the body)
//   Pose next = integrate_step(pose, {0.3, 0.5}, robot);     // one dt along the arc
//   if (disc_overlaps_any(field.grid, {next.x_m, next.y_m}, robot.radius_m)) next = pose;  // revert
//
// Units: metres, radians, seconds throughout; every struct field says its own.
#pragma once

#include "psfc/eval/collision.hpp"
#include "psfc/eval/field_geometry.hpp"
#include "psfc/eval/geometry.hpp"
#include "psfc/eval/kinematics.hpp"
#include "psfc/eval/noise.hpp"
#include "psfc/eval/raycast_grid.hpp"
#include "psfc/eval/robot.hpp"
#include "psfc/eval/sector_table.hpp"
#include "psfc/eval/sonar.hpp"
