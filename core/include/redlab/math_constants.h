#pragma once
/// \file
/// The mathematical constants of the whole project, defined once. The header sits at the root
/// of the include tree, not in kinematics/, because every subsystem needs pi, the text layer
/// below the methods included (its number parser reads "pi/12"), and a root header that
/// includes nothing can be included from any folder without a dependency upward.

namespace redlab {

/// pi to the 21 significant digits of the C library's M_PI, which the C++ standard does not
/// provide before C++20's std::numbers::pi; a literal, so that it is a constant expression.
inline constexpr double kPi = 3.14159265358979323846;

}  // namespace redlab
