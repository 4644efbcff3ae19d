// The validator's name suggestions (converters/validator/figure.h).
#include "converters/validator/figure.h"

#include "core/hanim_tables.h"

#include <gtest/gtest.h>

using namespace hanim;
using namespace hanim::validate;

TEST(ValidatorNames, NearestStandardJoint) {
  EXPECT_EQ(nearestStandardJoint("l_elbw", nullptr), "l_elbow");  // one deletion
  EXPECT_EQ(nearestStandardJoint("L_Hip", nullptr), "l_hip");     // case only
  EXPECT_EQ(nearestStandardJoint("x_pigtails", nullptr), "");     // nothing close
  // "l_tarsal_distal_interphalangeal_1": 1 edit from the ray-2..5 joints, 7 from the ray-1 joint
  // l_tarsal_interphalangeal_1. A humanoid with every other standard joint (JinLOA4) gets the one
  // it lacks suggested, since the others would only make duplicates.
  Figure f;
  for (const JointInfo& j : standardJoints())
    if (std::string(j.name) != "l_tarsal_interphalangeal_1") {
      FigureJoint used;
      used.standard = j.name;
      f.joints.push_back(used);
    }
  EXPECT_EQ(nearestStandardJoint("l_tarsal_distal_interphalangeal_1", nullptr), "l_tarsal_distal_interphalangeal_2");
  EXPECT_EQ(nearestStandardJoint("l_tarsal_distal_interphalangeal_1", &f), "l_tarsal_interphalangeal_1");
}
