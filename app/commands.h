// The program's commands. Each takes the arguments after its name and returns the exit code;
// errors are thrown as semdp::Error and turned into one line and an exit code by main().
#pragma once

#include <string>
#include <vector>

namespace semdp::app {

using Args = std::vector<std::string>;

int RunEnvs(const Args& args);
int RunInspect(const Args& args);
int RunPlan(const Args& args);
int RunBench(const Args& args);
int RunEval(const Args& args);
int RunTrain(const Args& args);
int RunTrainFollower(const Args& args);
int RunExportPolicy(const Args& args);
int RunSummarizeLog(const Args& args);
int RunSummarizeFalls(const Args& args);
int RunCompareEvals(const Args& args);
int RunView(const Args& args);
int RunScreenshot(const Args& args);
int RunRecord(const Args& args);

struct CommandEntry {
  const char* name;
  const char* summary;
  int (*run)(const Args&);
};
const std::vector<CommandEntry>& AllCommands();

}  // namespace semdp::app
