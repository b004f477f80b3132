#pragma once
// libcdb: Context Dependent Blending with fuzzy context rules (SPEC §2, §4, §7).
//
//   #include <psfc/cdb/cdb.hpp>
//   namespace cdb = psfc::cdb;
//   cdb::Controller controller(cdb::load_rule_table("results/bbc7.json"));  // or cdb::sfcr()
//   cdb::Percept p{};                      // 16 sonar ranges [m], pose, target
//   p.sonar_m.fill(5.0);
//   p.target_x_m = 3.0;
//   cdb::Command c = controller.command(p);        // hot path: (v [m/s], omega [rad/s])
//   cdb::StepTrace t = controller.step(p);         // the same plus bbc, weights, commands
//
// Bad rule-table files throw io::InputError, whose what() is "FILE: JSON_PATH: message".

#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/behaviour_coding.hpp"
#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/context.hpp"
#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/fll.hpp"
#include "psfc/cdb/fusion.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/memberships.hpp"
#include "psfc/cdb/percept.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/cdb/rule_coding.hpp"
#include "psfc/cdb/rule_table.hpp"
