// Everything a plugin author needs, in one include.
#pragma once

#include "bcse/collision_policy.hpp"
#include "bcse/ground_truth.hpp"
#include "bcse/params.hpp"
#include "bcse/plugin.hpp"
#include "bcse/roles/belief.hpp"
#include "bcse/roles/grasp_generator.hpp"
#include "bcse/roles/mapping.hpp"
#include "bcse/roles/reasoner.hpp"
#include "bcse/roles/robot_driver.hpp"
#include "bcse/roles/tracker.hpp"
#include "bcse/roles/views.hpp"
#include "bcse/stage.hpp"
#include "bcse/types.hpp"
#include "bcse/value.hpp"
#include "bcse/voxel_grid.hpp"
