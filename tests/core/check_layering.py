#!/usr/bin/python3
"""The include layering of issue 12, checked on the source tree (not by good intentions).

    check_layering.py ROOT [--rules robot,types,libagent]

Every quoted #include of every C++ file under ROOT's libagent/ and robot/ is resolved the way
the build resolves it (the including file's folder, then the include roots robot/, libagent/,
and utils/ for the tools) and checked against these rules:

  robot     robot/ never includes the tools' utils/ (utils/simulator, utils/vision, ...): the
            robot build must not need them.
  motion    robot/motion/ never sees vision: no file under robot/motion/ includes a header under
            robot/perception/vision/, directly or through the headers it includes.
  types     robot/types/ (the shared plain data libagent and runswift both use) includes only
            robot/types/, so the next rule holds for what libagent includes through it.
  libagent  libagent/ includes only itself and robot/types/ (the shared types): not robot/utils/
            (llog, speech, time), nor any other part of runswift, nor the tools.

Prints each violation as FILE:LINE: rule: what it includes (and through what) and exits 1 if
there is any, 0 otherwise. tests/core/layering_selftest.py plants one violation of each rule
in a copy of a small tree and checks that each is reported.
"""
import argparse
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = ('.hpp', '.cpp', '.h', '.cc', '.hpp.in', '.ipp')
ALL_RULES = ('robot', 'motion', 'types', 'libagent')


def sources(root, top):
    base = os.path.join(root, top)
    for d, dirs, files in os.walk(base):
        dirs[:] = sorted(x for x in dirs if not x.startswith('.'))
        for f in sorted(files):
            if f.endswith(SOURCES):
                yield os.path.join(d, f)


def includes(path):
    with open(path, encoding='utf-8', errors='replace') as f:
        for n, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield n, m.group(1)


class Tree:
    def __init__(self, root):
        self.root = os.path.realpath(root)
        self.roots = [os.path.join(self.root, r) for r in ('robot', 'libagent', 'utils')]
        self.cache = {}

    def rel(self, path):
        return os.path.relpath(path, self.root)

    def resolve(self, src, inc):
        """The file `#include "inc"` in `src` finds, or None (a system or generated header)."""
        for d in [os.path.dirname(src)] + self.roots:
            p = os.path.normpath(os.path.join(d, inc))
            if os.path.isfile(p):
                return p
        return None

    def under(self, path, folder):
        return self.rel(path).replace(os.sep, '/').startswith(folder.rstrip('/') + '/')

    def direct(self, src):
        if src not in self.cache:
            self.cache[src] = [(n, inc, self.resolve(src, inc)) for n, inc in includes(src)]
        return self.cache[src]

    def reaches(self, src, pred):
        """The first chain of includes from `src` to a file for which pred holds, or None."""
        seen = {src}
        stack = [(src, [])]
        while stack:
            f, chain = stack.pop()
            for n, inc, target in self.direct(f):
                if target is None or target in seen:
                    continue
                link = chain + [(f, n, inc)]
                if pred(target):
                    return link, target
                seen.add(target)
                stack.append((target, link))
        return None


def check(root, rules):
    t = Tree(root)
    found = []

    def report(src, n, rule, what):
        found.append(f'{t.rel(src)}:{n}: {rule}: {what}')

    for src in sources(t.root, 'robot'):
        for n, inc, target in t.direct(src):
            if target is None:
                continue
            if 'robot' in rules and t.under(target, 'utils'):
                report(src, n, 'robot', f'includes the tools\' {t.rel(target)} ("{inc}")')
            if 'types' in rules and t.under(src, 'robot/types') and not t.under(target, 'robot/types'):
                report(src, n, 'types', f'includes {t.rel(target)}: the shared types include only robot/types/')
        if 'motion' in rules and t.under(src, 'robot/motion'):
            hit = t.reaches(src, lambda p: t.under(p, 'robot/perception/vision'))
            if hit:
                chain, target = hit
                _, n, inc = chain[0]
                via = ' -> '.join(t.rel(f) for f, _, _ in chain[1:])
                report(src, n, 'motion', f'sees vision\'s {t.rel(target)} ("{inc}"' + (f' through {via})' if via else ')'))
    if 'libagent' in rules:
        for src in sources(t.root, 'libagent'):
            for n, inc, target in t.direct(src):
                if target is None or t.under(target, 'libagent') or t.under(target, 'robot/types'):
                    continue
                report(src, n, 'libagent', f'includes {t.rel(target)} ("{inc}"): libagent includes only '
                                           'itself and robot/types/')
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('root', help='the source tree (the repository root)')
    ap.add_argument('--rules', default=','.join(ALL_RULES), help='comma-separated: ' + ', '.join(ALL_RULES))
    a = ap.parse_args()
    rules = [r for r in a.rules.split(',') if r]
    bad = [r for r in rules if r not in ALL_RULES]
    if bad:
        ap.error(f'--rules: unknown rule {", ".join(bad)} (rules: {", ".join(ALL_RULES)})')
    for d in ('robot', 'libagent'):
        if not os.path.isdir(os.path.join(a.root, d)):
            ap.error(f'{a.root}: no {d}/ folder: not the repository root')
    found = check(a.root, rules)
    for f in found:
        print(f)
    print(f'check_layering: {len(found)} violation(s) of {", ".join(rules)} in {os.path.realpath(a.root)}')
    return 1 if found else 0


if __name__ == '__main__':
    sys.exit(main())
