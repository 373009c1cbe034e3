#pragma once
//! One status enum for every off-nominal condition the library reports (docs/conventions.md: statuses for
//! data that can really happen, asserts for programmer errors).
#include <cstddef>
#include <cstdint>

namespace srpgnc {

enum class Status : std::uint8_t {
  kOk = 0,
  kInvalidParameter,        //!< a configuration value is out of its admissible range
  kNonFinite,               //!< an input state or parameter is NaN or infinite
  kNearCircular,            //!< e below the singularity threshold: omega and f are not defined
  kNearEquatorial,          //!< sin(i) below the singularity threshold: raan is not defined
  kNearCircularEquatorial,  //!< both of the above
  kParabolic,               //!< e == 1 within tolerance: a is not defined (use p)
  kHyperbolic,              //!< e > 1: the orbit is unbound
  kSingularElements,        //!< the controller cannot use the elements (circular, equatorial or unbound)
  kNoControlAuthority,      //!< SRP cannot decrease V at this state (alpha = pi/2 commanded)
  kInsideReferenceSphere,   //!< spherical-harmonic series evaluated inside its reference sphere
  kMeasurementRejected,     //!< the navigation filter's innovation gate turned a measurement away
  kSingularInnovation,      //!< a measurement could not be predicted or its innovation covariance is singular
  kFilterDiverged,          //!< the navigation filter's covariance or rejections passed their limits
  kNotConfigured,           //!< step()/evaluate() called before a successful configure()
};

//! The number of statuses (arrays of counts indexed by Status).
inline constexpr std::size_t kStatusCount = static_cast<std::size_t>(Status::kNotConfigured) + 1;

//! Short stable name of a status, for logs and error messages.
[[nodiscard]] constexpr const char* toString(Status status) noexcept {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kInvalidParameter:
      return "invalid_parameter";
    case Status::kNonFinite:
      return "non_finite";
    case Status::kNearCircular:
      return "near_circular";
    case Status::kNearEquatorial:
      return "near_equatorial";
    case Status::kNearCircularEquatorial:
      return "near_circular_equatorial";
    case Status::kParabolic:
      return "parabolic";
    case Status::kHyperbolic:
      return "hyperbolic";
    case Status::kSingularElements:
      return "singular_elements";
    case Status::kNoControlAuthority:
      return "no_control_authority";
    case Status::kInsideReferenceSphere:
      return "inside_reference_sphere";
    case Status::kMeasurementRejected:
      return "measurement_rejected";
    case Status::kSingularInnovation:
      return "singular_innovation";
    case Status::kFilterDiverged:
      return "filter_diverged";
    case Status::kNotConfigured:
      return "not_configured";
  }
  return "unknown";
}

//! Result of validating a parameter struct: the status and, when it is not kOk, the name of the
//! first offending field (a string literal, never allocated).
struct [[nodiscard]] ParamStatus {
  Status status = Status::kOk;  //!< kOk or kInvalidParameter / kNonFinite
  const char* field = "";       //!< name of the offending field, "" when ok
  const char* rule = "";        //!< the rule it broke, e.g. "must be in [0, 1]"

  [[nodiscard]] constexpr bool ok() const noexcept { return status == Status::kOk; }
};

}  // namespace srpgnc
