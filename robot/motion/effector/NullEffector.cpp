#include "motion/effector/NullEffector.hpp"
// Header-only behaviour; this file keeps the library's one-file-per-class layout.
