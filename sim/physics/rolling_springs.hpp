#pragma once
// The EPSD rolling model's pass over the contacts ([contact] rolling_model = "epsd",
// sim/physics/contact/epsd_rolling.hpp). It runs after the contact kernels, which leave each
// touching contact's overlap and mu_r F_cn, and it advances each contact's spring torque M_k.
// Only scenes that ask for the model run it: the constant-torque path never enters this file.
#include <vector>

#include "sim/physics/contact/contact_parameters.hpp"
#include "sim/physics/contact_list.hpp"
#include "sim/physics/particles.hpp"
#include "sim/physics/wall.hpp"

namespace sandpile {

// Sets rolling_spring, rolling_torque (on `particle`) and rolling_resistance = |M| of every pair;
// an open contact forgets its spring.
void advance_pair_rolling_springs(const ContactParameters& params, const ParticleArrays& p, ContactList& pairs,
                                  double time_step);
void advance_wall_rolling_springs(const ContactParameters& params, const ParticleArrays& p, ContactList& contacts,
                                  const std::vector<Wall>& walls, double time_step);
// Adds the rolling torques to p.torque: +M on `particle`, -M on the other sphere of a pair.
// Lists without rolling springs add nothing.
void add_rolling_spring_torques(ParticleArrays& p, const ContactList& pairs, const ContactList& wall_contacts);

}  // namespace sandpile
