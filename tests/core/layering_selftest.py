#!/usr/bin/python3
"""check_layering.py can fail: in a small temporary tree laid out like the repository, a clean
tree passes, and each planted violation (one per rule, including one that goes through an
innocent header) is reported with its file, line and rule, and nothing else is.

    layering_selftest.py CHECK_LAYERING_PY
"""
import os
import subprocess
import sys
import tempfile

CLEAN = {
    'robot/types/body.hpp': '#pragma once\n#include <array>\n',
    'robot/types/SensorValues.hpp': '#pragma once\n#include "types/body.hpp"\n',
    'robot/utils/time.hpp': '#pragma once\n',
    'robot/utils/llog.hpp': '#pragma once\n#include "utils/time.hpp"\n',
    'robot/perception/vision/VisionTypes.hpp': '#pragma once\n#include "types/body.hpp"\n',
    'robot/perception/kinematics/Kinematics.hpp': '#pragma once\n#include "types/SensorValues.hpp"\n',
    'robot/recording/Codec.hpp': '#pragma once\n#include "perception/vision/VisionTypes.hpp"\n',
    'robot/motion/Motion.cpp': '#include "motion/Motion.hpp"\n#include "utils/llog.hpp"\n',
    'robot/motion/Motion.hpp': '#pragma once\n#include "perception/kinematics/Kinematics.hpp"\n#include <vector>\n',
    'libagent/core/Agent.cpp': '#include "core/Agent.hpp"\n#include "types/SensorValues.hpp"\n#include "Local.hpp"\n',
    'libagent/core/Agent.hpp': '#pragma once\n#include "block/Block.hpp"\n',
    'libagent/core/Local.hpp': '#pragma once\n',
    'libagent/block/Block.hpp': '#pragma once\n#include "AgentBuildInfo.hpp"  // generated: not in the tree\n',
    'utils/simulator/SimShm.hpp': '#pragma once\n',
    'utils/simulator/sim.cpp': '#include "simulator/SimShm.hpp"\n#include "utils/llog.hpp"\n',
}

# (file, line appended, the rule and the words check_layering must report for it)
PLANTED = [
    ('libagent/core/Agent.cpp', '#include "utils/time.hpp"', 'libagent', 'robot/utils/time.hpp'),
    ('robot/perception/vision/VisionTypes.hpp', '#include "simulator/SimShm.hpp"', 'robot', 'utils/simulator/SimShm.hpp'),
    ('robot/motion/Motion.cpp', '#include "perception/vision/VisionTypes.hpp"', 'motion',
     'robot/perception/vision/VisionTypes.hpp'),
    ('robot/motion/Motion.hpp', '#include "recording/Codec.hpp"', 'motion', 'through robot/recording/Codec.hpp'),
    ('robot/types/SensorValues.hpp', '#include "utils/time.hpp"', 'types', 'robot/utils/time.hpp'),
]


def write(root, files):
    for rel, text in files.items():
        p = os.path.join(root, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, 'w') as f:
            f.write(text)


def run(check, root):
    r = subprocess.run([sys.executable, check, root], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def main():
    check = sys.argv[1]
    failures = []
    with tempfile.TemporaryDirectory(prefix='layering-') as tmp:
        clean = os.path.join(tmp, 'clean')
        write(clean, CLEAN)
        rc, out = run(check, clean)
        if rc != 0 or '0 violation' not in out:
            failures.append(f'the clean tree did not pass (exit {rc}):\n{out}')
        for i, (rel, line, rule, words) in enumerate(PLANTED):
            root = os.path.join(tmp, f'planted{i}')
            files = dict(CLEAN)
            files[rel] = files[rel] + line + '\n'
            write(root, files)
            rc, out = run(check, root)
            n = files[rel].count('\n')
            # A planted header is reported where a file under the rule includes it (Motion.cpp
            # includes Motion.hpp), so look for the rule and the words, and the file for direct ones.
            reported = [l for l in out.splitlines() if f': {rule}: ' in l and words in l]
            direct = rule != 'motion' or rel.endswith('.cpp')
            if rc != 1 or not reported or (direct and not any(l.startswith(f'{rel}:{n}:') for l in reported)):
                failures.append(f'planted {rule} violation ({rel}: {line}) not reported as such (exit {rc}):\n{out}')
            others = [l for l in out.splitlines() if ': ' in l and not l.startswith('check_layering') and
                      f': {rule}: ' not in l]
            if others:
                failures.append(f'planted {rule} violation: other rules reported too:\n{out}')
    for f in failures:
        print('FAIL:', f)
    print(f'layering_selftest: {len(PLANTED)} planted violations and a clean tree, {len(failures)} failure(s)')
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
