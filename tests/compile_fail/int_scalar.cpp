// Must NOT compile: the scalar type of a threepoint point must be a floating-point type.
#include <threepoint/threepoint.hpp>

int main() {
  threepoint::spline<int, 2> s;
  return static_cast<int>(s.points.size());
}
