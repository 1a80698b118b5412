// Benchmarks that live in their own files.
#pragma once

#include "app/commands.h"

namespace semdp::app {

int BenchPlan(const Args& args);
int BenchPython(const Args& args);
int BenchRender(const Args& args);
int BenchSac(const Args& args);
int BenchTimeline(const Args& args);

}  // namespace semdp::app
