// The paper's Taylor bar (section 4.1): a cylinder of radius 3.2 mm and length 32.4 mm along z,
// impact face at z = 0; the quarter (x >= 0, y >= 0, symmetry planes x = 0 and y = 0) or the full
// bar. Lengths in m. Tetrahedra of size h (m):
//   gmsh -3 -setnumber h 1.2e-3 -setnumber quarter 1 taylor_bar.geo -o taylor_bar.msh
// mfstab generates the mesh of a scene's resolution on its first run (solver/mfstab/taylor_bar_scene).
SetFactory("OpenCASCADE");
DefineConstant[ h = {1.2e-3, Name "h"}, quarter = {1, Name "quarter"},
                radius = {3.2e-3, Name "radius"}, len = {32.4e-3, Name "length"} ];
If (quarter == 1)
  Cylinder(1) = {0, 0, 0, 0, 0, len, radius, Pi / 2};
Else
  Cylinder(1) = {0, 0, 0, 0, 0, len, radius};
EndIf
Mesh.MeshSizeMin = h;
Mesh.MeshSizeMax = h;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 1;     // Delaunay
Mesh.Optimize = 1;
Mesh.RandomSeed = 1;
Mesh.MshFileVersion = 4.1;
Mesh.Binary = 0;
