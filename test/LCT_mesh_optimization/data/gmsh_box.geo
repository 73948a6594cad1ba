// Two unit cubes side by side with physical groups, for test_gmsh.cpp:
//   gmsh -3 gmsh_box.geo -format msh41 -o gmsh_box_41.msh
//   gmsh -3 gmsh_box.geo -format msh41 -bin -o gmsh_box_41_binary.msh
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Physical Volume("left", 1) = {1};
Physical Volume("right", 2) = {2};
bottom() = Surface In BoundingBox{-0.1, -0.1, -0.1, 2.1, 1.1, 0.1};
Physical Surface("bottom", 10) = {bottom()};
all() = Surface{:};
Physical Surface("other", 20) = {all()};
Physical Surface("other", 20) -= {bottom()};
Mesh.MeshSizeMin = 0.5;
Mesh.MeshSizeMax = 0.5;
