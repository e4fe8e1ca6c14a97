add_library(bendlab_mesh
  topology.cpp
  validate.cpp
  generators.cpp
  quad_grid_detection.cpp
  obj_io.cpp
  vtk_writer.cpp
  curvature.cpp
  deformation_transfer.cpp
  delaunay.cpp
  unstructured.cpp
  unstructured_shells.cpp
)
target_link_libraries(bendlab_mesh PUBLIC bendlab_options)
target_link_libraries(bendlab_mesh PRIVATE tinyobjloader::tinyobjloader_double)
