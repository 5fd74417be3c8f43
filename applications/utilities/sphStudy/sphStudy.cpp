// Description
//     sphStudy: speed against accuracy for a case. Runs every variant of system/studyDict at
//     every spacing, each in a copy of the case under the study folder, one at a time, and
//     writes <folder>/study.csv (wall time, particle-steps/s, peak memory, steps, blow-ups,
//     the scores against their references) and the charts. A run whose record exists is
//     not run again: an interrupted study resumes where it stopped.

#include "case/Application.hpp"
#include "core/Error.hpp"
#include "dictionary/Dictionary.hpp"
#include "study/Study.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include <unistd.h>

namespace fs = std::filesystem;

int main(int argc, char** argv) {
    sph::ArgList args("sphStudy",
                      "Runs a study of the case: every variant of system/studyDict (a set of dictionary keys\n"
                      "and values) at every spacing, in copies under the study folder, one run at a time;\n"
                      "writes <folder>/study.csv and a chart per score (error against wall time, with the\n"
                      "Pareto front, and against the spacing). Finished runs are kept and not run again.\n"
                      "With a stability block, each variant climbs one setting's values until a run is\n"
                      "unstable, and <folder>/stability.png maps the stable range of each.",
                      {{"dict", "FILE", "the study dictionary (default: system/studyDict)"},
                       {"dryRun", "", "check the study and every run's settings, print the plan, and exit"},
                       {"proposeSpacings", "",
                        "print the spacings of a convergence study that sphSolve's start-up report proposes "
                        "(a copy of the case generated and dry-run), and exit"},
                       {"listKeys", "", "print the keys of system/studyDict, and exit"}});
    return sph::runApplication(args, argc, argv, [&](const sph::ArgList& a) {
        if (a.found("listKeys")) {
            std::cout << sph::documentSchema("studyDict");
            return;
        }
        fs::path root = fs::absolute(a.casePath()).lexically_normal();
        if (root.filename().empty()) root = root.parent_path();  // ("case/" and "." name the folder)
        const fs::path dictFile = a.found("dict") ? fs::absolute(a.value("dict")) : root / "system" / "studyDict";
        if (a.found("proposeSpacings")) {
            std::string report;
            const std::vector<sph::Real> spacings = sph::proposeSpacings(root, report);
            std::printf("%s", report.c_str());
            if (spacings.empty()) return;
            std::string list;
            for (const sph::Real dx : spacings) {
                char text[32];
                std::snprintf(text, sizeof text, "%s%g", list.empty() ? "" : ", ", dx);
                list += text;
            }
            std::printf("For system/studyDict:\nspacings: [%s]\n", list.c_str());
            return;
        }
        const sph::StudyPlan plan = sph::readStudyPlan(root, dictFile);
        const std::string dictName = dictFile.string();

        // what a run copy is made with: the run's settings, and sphSlamLoads without its plots
        auto copySettings = [&](const sph::StudyRunSpec& run) {
            std::vector<sph::StudySetting> settings = run.settings;
            if (plan.slamLoads) settings.push_back({"slamLoadsDict.plots", YAML::Node(false)});
            return settings;
        };
        // every run's settings checked before the first run is made
        const fs::path check = fs::temp_directory_path() / ("sphStudy-check-" + std::to_string(getpid()));
        try {
            for (const sph::StudyRunSpec& run : plan.runs) {
                fs::remove_all(check);
                sph::makeRunCase(root, plan.folder, check, copySettings(run), dictName);
            }
        } catch (...) {
            fs::remove_all(check);
            throw;
        }
        fs::remove_all(check);
        std::printf("sphStudy: %zu runs of %s in %s\n", plan.runs.size(), root.string().c_str(),
                    plan.folder.string().c_str());
        if (a.found("dryRun")) {
            for (const sph::StudyRunSpec& run : plan.runs)
                std::printf("  %-32s %s%s\n", run.name.c_str(), sph::describeSettings(run.settings).c_str(),
                            run.isDefault ? "  (default)" : "");
            return;
        }

        std::vector<sph::StudyResult> results(plan.runs.size());
        // a stability map: the values beyond an unstable run (or an error) are not run
        std::string stoppedLadder, stoppedBecause;
        for (std::size_t k = 0; k < plan.runs.size(); ++k) {
            const sph::StudyRunSpec& run = plan.runs[k];
            const fs::path runCase = plan.folder / run.name;
            sph::StudyResult& r = results[k];
            if (plan.hasStability && run.ladder == stoppedLadder) {
                r.status = "skipped";
                r.message = "not run: " + stoppedBecause;
                std::printf("run %zu/%zu %s: %s\n", k + 1, plan.runs.size(), run.name.c_str(), r.message.c_str());
                continue;
            }
            const bool kept = sph::readStudyResult(runCase, run, r);
            if (!kept) {
                if (fs::exists(runCase)) {
                    // an interrupted run of this study (its marker): made again from the start
                    if (!fs::exists(runCase / ".sphStudyRun"))
                        sph::fail(runCase.string() + " exists and is not a run of this study: move it away");
                    fs::remove_all(runCase);
                }
                fs::create_directories(runCase);
                std::ofstream(runCase / ".sphStudyRun")
                    << "a run of sphStudy, made again when it has no studyResult.yaml\n";
                sph::makeRunCase(root, plan.folder, runCase, copySettings(run), dictName);
                std::printf("run %zu/%zu %s: %s\n", k + 1, plan.runs.size(), run.name.c_str(),
                            sph::describeSettings(run.settings).c_str());
                std::fflush(stdout);
                r = sph::runStudyCase(plan, runCase);
                sph::writeStudyResult(runCase, run, r);
                if (!plan.keepStates && r.status == "finished") sph::removeRunStates(runCase);
            }
            std::string scores;
            for (const sph::StudyScore& s : plan.scores)
                if (r.scores.count(s.name)) {
                    char text[128];
                    std::snprintf(text, sizeof text, ", %s %.5g (%+.2f%%)", s.name.c_str(), r.scores.at(s.name),
                                  100 * (r.scores.at(s.name) / r.references.at(s.name) - 1));
                    scores += text;
                }
            std::string why, stability;
            if (plan.hasStability) {
                const bool stable = sph::isStable(plan, r, results[run.ladderStart], &why);
                stability = r.status == "error" ? ", no verdict (an error)" : stable ? ", stable" : ", unstable";
                if (!stable)
                    stoppedLadder = run.ladder,
                    stoppedBecause = run.name + (r.status == "error" ? " ended with an error" : " was unstable");
                if (!stable && r.status == "finished") stability += ": " + why;
            }
            std::printf("run %zu/%zu %s: %s%s in %.1f s, %.3g particle-steps/s, %.0f MB%s%s%s\n", k + 1,
                        plan.runs.size(), run.name.c_str(), r.status.c_str(), kept ? " (kept from before)" : "",
                        r.wallTime, r.particleStepsPerSecond, r.peakMemoryMB, scores.c_str(), stability.c_str(),
                        r.status == "failed" || r.status == "error" ? (": " + r.message).c_str() : "");
            std::fflush(stdout);
        }
        sph::writeStudyTable(plan, results, plan.folder / "study.csv");
        std::printf("Wrote %s\n", (plan.folder / "study.csv").string().c_str());
    });
}
