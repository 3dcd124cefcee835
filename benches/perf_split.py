#!/usr/bin/env python3
"""Where the samples of a perf profile go, below one function: each symbol's
self and inclusive share of the samples whose stack contains PATTERN (the
split of docs/performance.md's profile table).

    perf record -F 2000 --call-graph dwarf,16384 -o qt.perf \
        target/release/nmpcc simulate MODEL --scenario S -q
    perf script -i qt.perf | python3 benches/perf_split.py "ipm::solve_unscaled"
"""
import collections
import re
import sys

pat = sys.argv[1]

selfc = collections.Counter(); incl = collections.Counter(); total = 0; kept = 0
stack = []
def flush():
    global total, kept
    if not stack: return
    total += 1
    if any(pat in s for s in stack):
        kept += 1
        selfc[stack[0]] += 1
        seen=set()
        for s in stack:
            if s not in seen:
                incl[s]+=1; seen.add(s)
for line in sys.stdin:
    line=line.rstrip('\n')
    if not line.strip():
        flush(); stack=[]; continue
    if line.startswith((' ','\t')):
        parts=line.strip().split(' ',1)
        if len(parts)==2:
            sym=re.sub(r'\+0x[0-9a-f]+$','',parts[1].rsplit(' (',1)[0])
            stack.append(sym[:110])
    else:
        stack=[]
flush()
print(f"samples {total}, with {pat}: {kept}")
print("--- self"); 
for s,c in selfc.most_common(35): print(f"{100*c/kept:6.2f}% {s}")
print("--- inclusive")
for s,c in incl.most_common(60): print(f"{100*c/kept:6.2f}% {s}")
