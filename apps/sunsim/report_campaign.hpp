// report_campaign.hpp — the campaign section of `sunsim report --campaign NAME[,NAME...]` (report_campaign.cpp):
// for each campaign, from OUTDIR/NAME.campaign.json (written by `sunsim campaign`), the success rate of each
// criterion with its 95 % Wilson interval, the statistics of the key metrics (count, mean, P50, P95, P99, max)
// and the figures of scripts/plot_campaign.sh (OUTDIR/figures/NAME/*.png), linked by relative path.
// Text only: every number is quoted from campaign.json as written there; nothing is recomputed.
//
// Errors: a missing or malformed NAME.campaign.json -> adcs::DataError naming the file (exit 4). A missing figure
// is not an error: the section says so and `missing_figures` lists it (run scripts/plot_campaign.sh first).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sunsim {

struct CampaignSection {
  std::string markdown;                      // "## Campaigns" and one subsection per campaign
  std::vector<std::string> missing_figures;  // paths of the expected PNGs not found
};

/// The section for the campaigns `names` of the folder `dir`; figure links are relative to `report_dir`.
CampaignSection campaign_section(const std::filesystem::path& dir, const std::vector<std::string>& names,
                                 const std::filesystem::path& report_dir);

}  // namespace sunsim
