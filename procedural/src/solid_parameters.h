#pragma once
// The parameter declarations and reader (texgen/procedural/parameters.hpp) under the names
// the solid patterns use.

#include "texgen/procedural/parameters.hpp"
#include "texgen/procedural/solid.hpp"

namespace texgen::procedural::solid_impl {

using procedural::choice_parameter;
using procedural::number_parameter;
using procedural::ParameterReader;
using procedural::ramp_parameter;
using procedural::vector_parameter;

}  // namespace texgen::procedural::solid_impl
