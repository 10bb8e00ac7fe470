#pragma once
// The benchmark's scenes: the real aorta pair, a synthetic angiogram around the real BraVa
// cerebral tree (0.5 mm voxels), the brain-scale phantom (512x512x256), the default phantom,
// or any volume and tree given on the command line.
#include <string>

#include "model/phantom.h"

namespace tc {

struct BenchScene {
  std::string name;
  Scene scene;
};

// name: aorta, brava, brain or phantom; dataDir holds the shared data folders.
BenchScene makeBenchScene(const std::string& name, const std::string& dataDir);
BenchScene loadBenchScene(const std::string& volume, const std::string& tubes, const std::string& frame);

}  // namespace tc
