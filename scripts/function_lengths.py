#!/usr/bin/env python3
"""Lists the longest functions in C++ sources, read by brace depth (no compiler).

Usage: scripts/function_lengths.py [--max N] [--top K] FOLDER...
Prints the K longest functions (lines from the signature's first line to the closing
brace; lambdas count toward the function that holds them). With --max, exits 1 when
any function is longer than N lines (docs/design.md#conventions).
"""
import os, re, sys

def clean(text):
    text = re.sub(r'/\*.*?\*/', lambda m: '\n' * m.group(0).count('\n'), text, flags=re.S)
    text = re.sub(r'R"(\w*)\((.*?)\)\1"', lambda m: '""' + '\n' * m.group(0).count('\n'), text, flags=re.S)
    out = []
    for line in text.split('\n'):
        line = re.sub(r'//.*', '', line)
        line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
        line = re.sub(r"'(\\.|[^'\\])*'", "''", line)
        out.append(line)
    return out

def functions(path):
    lines = clean(open(path, errors='replace').read())
    stack = []  # (kind, start_line)
    head = ''
    head_line = 0
    found = []
    for n, line in enumerate(lines, 1):
        if line.strip().startswith('#'):
            continue
        for ch in line:
            if ch == '{':
                in_fn = any(k == 'fn' for k, _ in stack)
                h = head.strip()
                is_fn = (not in_fn and ')' in h and not re.match(r'^(namespace|struct|class|enum|union)\b', h)
                         and not re.search(r'=\s*$', h) and not h.endswith(','))
                stack.append(('fn' if is_fn else 'other', head_line or n))
                head = ''
                head_line = 0
            elif ch == '}':
                if stack:
                    kind, start = stack.pop()
                    if kind == 'fn':
                        found.append((n - start + 1, path, start))
                head = ''
                head_line = 0
            elif ch == ';':
                head = ''
                head_line = 0
            else:
                if not head.strip() and not ch.isspace():
                    head_line = n
                head += ch
        head += ' '
    return found

def main():
    args = sys.argv[1:]
    most, top = None, 10
    while args and args[0].startswith('--'):
        flag, value = args[0], int(args[1])
        args = args[2:]
        if flag == '--max':
            most = value
        elif flag == '--top':
            top = value
        else:
            sys.exit(f'function_lengths.py: unknown option {flag}')
    found = []
    for root in args:
        for dp, _, fs in os.walk(root):
            for f in fs:
                if f.endswith(('.cpp', '.hpp', '.h', '.cc')):
                    found += functions(os.path.join(dp, f))
    found.sort(reverse=True)
    for length, path, line in found[:top]:
        print(f'{length:4d} {path}:{line}')
    if most is not None:
        over = [f for f in found if f[0] > most]
        if over:
            print(f'{len(over)} function(s) longer than {most} lines')
            sys.exit(1)

main()
