#pragma once
// Default gains of the qp preset derived from a robot's size, so that a new robot needs a
// config with few or no gains. The qp preset's gains were tuned on Dodo; each is scaled
// from Dodo's to the robot by the physical quantity it acts on and the robot's natural
// time scale 1/w, w = sqrt(g / h) (h the COM height above the soles):
//
//   K_t = K_t,Dodo (m / m_Dodo) (w / w_Dodo)^2      D_t = D_t,Dodo (m / m_Dodo) (w / w_Dodo)
//   K_r = K_r,Dodo (I / I_Dodo) (w / w_Dodo)^2      D_r = D_r,Dodo (I / I_Dodo) (w / w_Dodo)
//   dcm_gain, push_observer_gain        x (w / w_Dodo)           (rates, 1/s)
//   foot_hold_kp, posture_kp            x (w / w_Dodo)^2         (accelerations per error)
//   foot_hold_kd, posture_kd            x (w / w_Dodo)
//   joint_damping = joint_damping,Dodo (L / L_Dodo) (w / w_Dodo) (a torque per velocity)
//   acceleration_weight                 x (I / I_Dodo)^2         (moment^2 per acceleration^2)
//   swing_time, unload_time, load_time  x (w_Dodo / w)           (times: a pendulum of
//                                                                 height h falls in ~ 1/w)
//   step_height                         x (h / h_Dodo)           (a clearance: legs ~ h)
//
// with m the total mass, I the whole-body rotational inertia about the COM (mean of its
// roll and pitch moments, at the keyframe) and L the mean joint-space inertia M_ii of the
// leg joints at the keyframe. The stepping fields are scaled from qp-step's values (Dodo's);
// its crouch (a share) and max_steps (a count) are not scaled. Which field scales how is
// its row's GainScaling in the table of preset fields (preset_fields.h). Every derived
// value is rounded to 3 significant digits, so Dodo's own quantities give back exactly its
// tuned gains (and qp-step's stepping constants).

#include <string>
#include <vector>

#include "poise/control/preset.h"

namespace poise::control {

// The quantities the gains scale with, SI units.
struct ModelScale {
  double mass = 0;                // total mass, kg
  double com_height = 0;          // COM height above the soles at the keyframe, m
  double gravity = 9.81;          // |g|, m/s^2
  double rotational_inertia = 0;  // mean roll/pitch inertia about the COM, kg m^2
  double leg_inertia = 0;         // mean M_ii of the leg joints, kg m^2
  double timestep = 0;            // the physics (and control) step, s; 0: not known
  // w = sqrt(g / h), 1/s
  double NaturalFrequency() const;
};

// Dodo's quantities (models/dodo, keyframe stand), the reference of the scaling.
ModelScale DodoScale();

// The qp preset's gains as tuned on Dodo (models/dodo/dodo.yaml): the built-in qp preset.
Preset DodoTunedGains();

// The names (as in a robot config's presets section) of the fields DeriveGains() sets: the
// table's rows with a scaling, in its order.
const std::vector<std::string>& DerivedGainFields();

// The preset with the fields of DerivedGainFields() replaced by their values scaled from
// Dodo's tuned gains to s (a field of a feature the preset has off, such as stepping in
// qp, stays off), the push observer's kept to half its stable limit at s's
// timestep (kMaxObserverGainSteps: a coarse step slows it). Throws std::invalid_argument naming the quantity when one of s
// is not finite and positive.
Preset DeriveGains(const ModelScale& s, Preset preset);

// Copies the named fields (names of DerivedGainFields()) from one preset to another.
void CopyGainFields(const Preset& from, const std::vector<std::string>& fields, Preset* to);

// x rounded to 3 significant digits (0 stays 0).
double RoundToThreeDigits(double x);

}  // namespace poise::control
