#pragma once
//! Constant-density gravity field of a shape model: the computation behind
//! `srpgnc gravity-from-shape`, shared with the regression test that regenerates the committed
//! coefficient files.
#include <map>
#include <string>

#include "srpgnc/io/mesh_file.hpp"
#include "srpgnc/io/sh_file.hpp"
#include "srpgnc/ground/shape_harmonics.hpp"

namespace srpgnc::io {

struct ShapeField {
  Mesh mesh;
  ground::MassProperties mass;    //!< about the mesh origin
  double maxVertexRadius = 0.0;   //!< [m] about the centre of mass
  ShCoefficients16 coefficients;  //!< about the centre of mass, mesh axes
  std::map<std::string, std::string> header;
};

//! refRadius <= 0 means: the maximum vertex radius about the centre of mass, rounded up to the
//! metre. The mesh file is read in km (the staged shape models' unit).
[[nodiscard]] ShapeField computeShapeField(const std::string& meshFile, int degree, double mu, double refRadius);

}  // namespace srpgnc::io
