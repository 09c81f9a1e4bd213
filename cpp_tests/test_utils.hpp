// Test helpers: Eigen comparisons with readable failure messages.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>

#define EXPECT_EIGEN_NEAR(a, b, tol)                                                        \
  do {                                                                                      \
    const auto& _a = (a);                                                                   \
    const auto& _b = (b);                                                                   \
    ASSERT_EQ(_a.rows(), _b.rows());                                                        \
    ASSERT_EQ(_a.cols(), _b.cols());                                                        \
    const double _err = (_a - _b).cwiseAbs().maxCoeff();                                    \
    std::ostringstream _os;                                                                 \
    _os << "\n" #a " =\n" << _a << "\n" #b " =\n" << _b;                                    \
    EXPECT_LE(_err, (tol)) << _os.str();                                                    \
  } while (0)

/// Expects `stmt` to throw `type` (or a subclass) whose message contains `fragment`.
#define EXPECT_THROW_MESSAGE(stmt, type, fragment)                                          \
  do {                                                                                      \
    try {                                                                                   \
      stmt;                                                                                 \
      ADD_FAILURE() << "expected " #type " from " #stmt;                                   \
    } catch (const type& e) {                                                               \
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)                    \
          << "message '" << e.what() << "' lacks '" << fragment << "'";                     \
    }                                                                                       \
  } while (0)

/// Expects `stmt` to throw std::invalid_argument whose message contains `fragment`.
#define EXPECT_INVALID(stmt, fragment) EXPECT_THROW_MESSAGE(stmt, std::invalid_argument, fragment)
