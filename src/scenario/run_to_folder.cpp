#include "ftsim/scenario/run_to_folder.hpp"

#include "ftsim/io/csv.hpp"
#include "ftsim/record/folder_sinks.hpp"

namespace ftsim {

RunOutput run_to_folder(
    const Scenario& s, const std::string& dir, std::shared_ptr<const ShipModel> ship, RowSink* also,
    const std::vector<std::pair<std::string, std::string>>& extra,
    const std::function<void(const OutputFolder&, const RunOutput&)>& before_commit) {
  OutputFolder folder(dir);
  RunOutput run;
  {
    FolderSinks files(folder, default_folder_sinks(), also);
    run = run_scenario(s, std::move(ship), RunRecording{&files, false});
  }
  write_run_files(run, folder.path(), /*events_streamed=*/true);
  for (const auto& [name, text] : extra) io::write_file_atomic(folder.file(name), text);
  if (before_commit) before_commit(folder, run);
  folder.commit();
  return run;
}

}  // namespace ftsim
