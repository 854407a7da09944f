// Parameters that several of the paper's blocks share, declared once
// (docs/paper_blocks.md): the airframe of the mixer and the rotors, and the
// initial state of the extended state observers (leso, neso).
#pragma once

#include "blockflow/engine/param_spec.h"

namespace blockflow::quadrotor_params {

inline const ParamSpec kArm{.name = "l",
                            .type = ParamType::kReal,
                            .unit = "m",
                            .default_value = "0.2",
                            .constraint = Constraint::Positive(),
                            .doc = "arm length"};
inline const ParamSpec kThrust{.name = "kT",
                               .type = ParamType::kReal,
                               .default_value = "2.5e-5",
                               .constraint = Constraint::Positive(),
                               .doc = "thrust coefficient, N per (rad/s)^2"};
inline const ParamSpec kMoment{.name = "kM",
                               .type = ParamType::kReal,
                               .default_value = "1.2e-6",
                               .constraint = Constraint::Positive(),
                               .doc = "drag moment coefficient, N*m per (rad/s)^2"};
inline const ParamSpec kObserverInitial{
    .name = "initial",
    .type = ParamType::kVector,
    .unit = "any",
    .default_value = "0",
    .doc = "initial z: 3*width values (z1, z2, z3 of each channel) or one for all"};

}  // namespace blockflow::quadrotor_params
