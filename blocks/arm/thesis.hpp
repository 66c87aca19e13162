// The thesis's three-link arm (section 3.3, Fig. 3.3) as a Denavit-Hartenberg
// chain: waist, shoulder and elbow, reproducing the M and Q of section 3.3.1.
#pragma once

#include "blocks/arm/chain.hpp"

namespace clyde::blocks::arm {

// alpha = (pi/2, 0, 0), a = (0, l2, l3), d = (l1, 0, 0); theta2 and theta3
// from the horizontal; centres of mass at mid-link; gravity G down the waist
// axis. Inertias about each centre on its DH frame's axes: links 2 and 3 have
// x along the link, y perpendicular to it in the vertical plane, z the joint
// axis; link 1's y is the vertical.
Chain thesis_three_link(double m1, double m2, double m3, double l1, double l2, double l3,
                        double G, double I1x, double I1y, double I1z, double I2x, double I2y,
                        double I2z, double I3x, double I3y, double I3z);

}  // namespace clyde::blocks::arm
