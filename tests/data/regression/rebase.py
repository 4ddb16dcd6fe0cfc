#!/usr/bin/env python3
"""Re-base the regression references (tests/data/regression/<case>.json) on the outputs of a sunsim binary.

Only for a deliberate change of the assignment runs' bits (the performance issue allows last-bit changes of a
speed-up, stated in its commit): the new CSV digest and summary become the bit-identity reference, and the
`before` block (624aba4's summary, the version before any such change) is kept as it was, for the test that
holds every summary value to it at the README's printed precision.

    tests/data/regression/rebase.py build/sunsim COMMIT
"""
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))


def digest(path, ncols):
    """FNV-1a 64 over the first ncols fields of every non-comment line, each followed by a newline (the test's)."""
    h, rows = 0xcbf29ce484222325, 0
    with open(path, 'rb') as f:
        for line in f:
            line = line.rstrip(b'\n')
            if line.startswith(b'#'):
                continue
            fields = line.split(b',')[:ncols]
            for byte in b','.join(fields) + b'\n':
                h = ((h ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
            rows += 1
    return '%016x' % h, rows


def main():
    if len(sys.argv) != 3:
        sys.exit('usage: rebase.py SUNSIM_BINARY COMMIT')
    binary, commit = sys.argv[1], sys.argv[2]
    for name in ('case4000', 'case6000'):
        ref_path = os.path.join(HERE, name + '.json')
        with open(ref_path) as f:
            ref = json.load(f)
        before = ref.get('before') or {'what': ref['what'], 'summary': ref['summary']}
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([binary, 'run', '-q', '-c', os.path.join(SRC, 'configs', name + '.json'), '-o', d],
                           check=True)
            h, rows = digest(os.path.join(d, name + '.csv'), ref['csv_columns'])
            with open(os.path.join(d, name + '.summary.json')) as f:
                summary = json.load(f)
        new = {
            'csv_columns': ref['csv_columns'],
            'csv_fnv1a64': h,
            'csv_rows': rows,
            'summary': {k: summary[k] for k in before['summary']},
            'what': 'the 24-h run of configs/%s.json as shipped at commit %s' % (name, commit),
            'before': before,
        }
        with open(ref_path, 'w') as f:
            json.dump(new, f, indent=2, sort_keys=True)
            f.write('\n')
        print('%s: %s, %d rows' % (name, h, rows))


if __name__ == '__main__':
    main()
