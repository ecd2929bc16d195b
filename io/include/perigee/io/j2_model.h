#pragma once

#include "perigee/flight/dynamics.h"

#include <optional>
#include <string>

namespace perigee::io {

// What the user asked of J2 for a departure: the body's model, none, or a value of their own.
struct J2Choice {
    enum class Kind { BodyModel, Off, Value };
    Kind kind = Kind::BodyModel;
    double value = 0.0;                    // Value only
    std::optional<double> referenceRadius; // Value only, m; unset: the body model's

    static J2Choice bodyModel() { return {Kind::BodyModel, 0.0, std::nullopt}; }
    static J2Choice off() { return {Kind::Off, 0.0, std::nullopt}; }
    static J2Choice custom(double j2, std::optional<double> radius) { return {Kind::Value, j2, radius}; }
};

// Where the J2 that is flown comes from.
enum class J2Source {
    BodyModel, // the body's model: its J2 at its reference radius
    NoModel,   // the body's model was asked for but the body has none: point mass
    Off,       // point mass by choice
    Custom,    // the user's value
};

struct J2Model {
    J2Source source = J2Source::Off;
    double j2 = 0.0;
    double referenceRadius = 0.0;          // m; 0 when a custom J2 has no radius to take
    const Oblateness* bodyModel = nullptr; // the body's model (its citation), when it has one
};

// The J2 and reference radius a departure flies for `choice`, from the body's model
// (findOblateness) where the choice leaves them to it. An empty bodyKey is no body (a custom
// mu): no model. A custom J2 with neither a radius given nor a body model keeps
// referenceRadius 0, which only J2 = 0 may fly (validateZonalField); the caller says so.
J2Model resolveJ2(const std::string& bodyKey, const J2Choice& choice);

} // namespace perigee::io
