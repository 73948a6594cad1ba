// A unit square with physical groups, for test_gmsh.cpp:
//   gmsh -2 gmsh_square.geo -format msh41 -o gmsh_square_41.msh
//   gmsh -2 gmsh_square.geo -format msh22 -o gmsh_square_22.msh
lc = 0.5;
Point(1) = {0, 0, 0, lc};
Point(2) = {1, 0, 0, lc};
Point(3) = {1, 1, 0, lc};
Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Point("corner", 7) = {1, 3};
Physical Curve("bottom", 11) = {1};
Physical Curve("sides", 12) = {2, 3, 4};
Physical Surface("domain", 5) = {1};
