#pragma once
// What a measurement sees of a step beyond the state between steps, one
// design for every scene. `start` runs before the first stage: the
// velocities the step starts from (simple shear takes its kinetic stress
// there, at the velocities the SLLOD work used). `solved` runs after the
// solve, before the positions move: this step's impulses, the end-of-step
// velocities and the start-of-step positions (contact stress, profiles).
// A scene calls the ones that are set; an empty observer costs nothing, so a
// run pays only for what it measures.
#include <functional>

namespace cdrheo {

template <class Scene>
struct StepObserver {
  std::function<void(const Scene&)> start, solved;
};

}  // namespace cdrheo
