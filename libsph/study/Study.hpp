#pragma once
// Description
//     sphStudy's parts: the plan read from system/studyDict (variants x spacings, scores),
//     the run copies (a case's inputs with a variant's settings applied, each changed file
//     checked against its own schema), and the runs themselves (sphGenerate, sphSolve, then
//     sphSlamLoads and the postProcess commands), whose figures are kept in each run folder
//     (studyResult.yaml) so that a finished run is not run again.

#include "core/Types.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph {

struct StudySetting {
    std::string path;  // file.key[.key ...], e.g. sphSchemes.kernel
    YAML::Node value;
};

struct StudyScore {
    std::string name, type;  // type: slamLoads or table
    std::string quantity, reference;  // slamLoads: the summary's row
    std::string file, column;  // table
    bool hasAt = false, hasReferenceValue = false;
    Real at = 0, referenceValue = 0;
};

struct StudyRunSpec {
    std::string name, variant;  // name: the run folder's, <variant>-dx<dx> (or the variant's)
    Real dx = 0;  // 0: the case's own
    bool isDefault = false;
    std::vector<StudySetting> settings;  // the study's, the variant's, sphGenerateDict.dx, the stability value
    std::string ladder;  // stability map: the variant and spacing whose values this run climbs
    std::size_t ladderStart = 0;  // the index in StudyPlan::runs of its ladder's first run
    Real stabilityValue = 0;
};

//- A stability map: one setting taken along its values until a run is unstable
struct StudyStability {
    std::string parameter;  // file.key, e.g. controlDict.CFL
    std::vector<Real> values;
    bool hasMaxChange = false;
    Real maxChangePercent = 0;  // a score's change from the ladder's first run that is unstable
};

//- Another code's result on the same case: drawn and tabled beside the runs, not run
struct StudyPeer {
    std::string name, source;
    Real dx = 0, wallTime = 0;  // dx 0: not given
    std::map<std::string, Real> scores;
};

struct StudyPlan {
    std::filesystem::path caseRoot, folder;
    std::vector<StudyRunSpec> runs;
    std::vector<StudyScore> scores;
    std::vector<StudyPeer> peers;
    std::vector<std::string> postProcess;
    bool hasStability = false;
    StudyStability stability;
    long threads = 0;
    bool slamLoads = false;  // a score reads sphSlamLoads' summary
    bool plots = true;
    bool keepStates = true;  // false: a finished run's time folders and series are removed once scored
};

//- What one run gave; status: finished, failed (sphSolve stopped: a blow-up, a violated
//  limit; with its message), error (sphGenerate, sphSlamLoads, a postProcess command or a
//  score failed: not a verdict on stability) or, in a stability map, skipped (beyond the
//  first unstable value, or after an error)
struct StudyResult {
    std::string status, message;
    Real wallTime = 0, particleStepsPerSecond = 0, peakMemoryMB = 0, endTime = 0;
    long steps = 0;
    std::map<std::string, Real> scores, references;
};

//- Read system/studyDict of the case (or the file given) into the plan
StudyPlan readStudyPlan(const std::filesystem::path& caseRoot, const std::filesystem::path& studyDict);

//- In a stability map: whether a run is stable (finished, its scores within maxChangePercent
//  of those of its ladder's first run, first), and why not
bool isStable(const StudyPlan& plan, const StudyResult& result, const StudyResult& first, std::string* why = nullptr);

//- A settings list as one line of text (what a run folder's result was made with)
std::string describeSettings(const std::vector<StudySetting>& settings);

//- Copy the case's inputs into dest (system/, constant/, other files and folders; no time
//  folders, postProcessing/, .pvd series, logs or the study folder) and apply the settings,
//  each changed file checked against its schema; what studyDict says is where(what) for errors
void makeRunCase(const std::filesystem::path& caseRoot, const std::filesystem::path& studyFolder,
                 const std::filesystem::path& dest, const std::vector<StudySetting>& settings,
                 const std::string& studyDictName);

//- Remove a run case's particle states (its time folders, 0/ included, and .pvd series),
//  keeping its dictionaries, logs, postProcessing/ and record
void removeRunStates(const std::filesystem::path& runCase);

//- Run the applications in a prepared run case; never throws for a failed run (the result says)
StudyResult runStudyCase(const StudyPlan& plan, const std::filesystem::path& runCase);

//- The spacings of a convergence study that sphSolve's start-up report ("What the scene
//  needs", its Convergence line) proposes for the case, from a copy of its inputs generated
//  and dry-run in a temporary folder; empty where it proposes none. report: the report's
//  Resolution and Convergence lines, or why there are none
std::vector<Real> proposeSpacings(const std::filesystem::path& caseRoot, std::string& report);

//- Result files: written at the end of a run (atomically), read to resume
void writeStudyResult(const std::filesystem::path& runCase, const StudyRunSpec& run, const StudyResult& result);
bool readStudyResult(const std::filesystem::path& runCase, const StudyRunSpec& run, StudyResult& result);

//- The study table, one row per run, and its charts (etc/postProcessing/plotStudy.py)
void writeStudyTable(const StudyPlan& plan, const std::vector<StudyResult>& results, const std::filesystem::path& file);

}  // namespace sph
