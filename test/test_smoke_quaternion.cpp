#include <gtest/gtest.h>

#include "Quaternion.h"

TEST(QuaternionCourseValues, LengthOfTheHandoutExample) {
  EXPECT_NEAR(Quaternion(2.3f, 1.2f, 2.1f, 3.0f).length(), 4.487761f, 1e-5f);
}
