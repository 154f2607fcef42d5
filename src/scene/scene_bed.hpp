// The bed a scene describes: its packing and, where the scene supplies them, the normal forces of its
// contacts (a contact file, a LIGGGHTS/LAMMPS pair dump, or a DEM settling run).
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/dem/generators.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

struct SceneBed {
  Packing packing;
  std::optional<std::vector<ContactForce>> contact_forces;
  std::optional<dem::DemSummary> dem;  // when the bed was settled for this run
  std::optional<DumpRecord> dump;      // when the bed was read from LIGGGHTS/LAMMPS dumps
  std::vector<std::string> warnings;   // about the input (e.g. atom types read as one material)
};

// Builds (lattice, DEM) or reads (CSV, dump; embedded files for the embedded default scene) the bed.
// Throws tpdnet::Error for bad input and for a DEM run that does not settle within its step limit.
SceneBed make_scene_bed(const Scene& scene, const MaterialLibrary& materials,
                        const dem::SettleProgressFn& progress = {});

// The settles of a [dem] target_porosity search by friction coefficient, kept by the caller so that
// searches for several targets on the same bed spec (same seed) settle each friction once.
using FrictionTrials = std::map<double, dem::GeneratedBed>;

// Settles a DEM scene (source = "dem"); the error names the scene when it does not settle. With
// [dem] target_porosity, `trials` (when given, for this scene's bed spec only) holds the settles made.
dem::GeneratedBed settle_scene_bed(const Scene& scene, const MaterialLibrary& materials,
                                   const dem::SettleProgressFn& progress = {}, FrictionTrials* trials = nullptr);

}  // namespace tpdnet
