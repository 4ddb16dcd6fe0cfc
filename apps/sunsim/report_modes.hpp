// report_modes.hpp — the report's section for a run flown by the flight-software modes (modes.enabled): the
// issue's acceptance table from the run's summary, and the figures of scripts/plot_modes.sh (fig19-21).
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace sunsim {

/// Whether the resolved config flies the modes (modes.enabled true).
bool runs_modes(const nlohmann::json& config);

/// Appends "### Flight-software modes: NAME" to md. `figure(md, png, alt)` embeds one figure (the report's own
/// helper: it records a missing file); `fig_dir` is OUTDIR/figures/NAME.
void modes_section(std::ostringstream& md, const std::string& name, const nlohmann::json& summary,
                   const nlohmann::json& config, const std::filesystem::path& fig_dir,
                   const std::function<void(std::ostringstream&, const std::filesystem::path&, const std::string&)>& figure);

}  // namespace sunsim
