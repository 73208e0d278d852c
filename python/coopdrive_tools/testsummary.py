"""Counts the gtest/rostest/pytest JUnit results under a folder and prints the
closing line 'N passed, N failed, N skipped' (exit 1 if any failed or none ran).

  python -m coopdrive_tools.testsummary [results folder, default build/coopdrive/test_results]"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET


def count(root):
    """(total, failed, skipped) over every JUnit file under root; prints what is wrong."""
    total = failed = skipped = 0
    for path in glob.glob(os.path.join(root, '**', '*.xml'), recursive=True):
        try:
            tree = ET.parse(path).getroot()
        except ET.ParseError:  # a run cut off while writing it: one failed test, not none
            total += 1
            failed += 1
            print('unreadable result file:', path)
            continue
        suites = [tree] if tree.tag == 'testsuite' else tree.findall('testsuite')
        for s in suites:
            case_failures = 0
            if os.path.basename(path).startswith('rosunit-') and not list(s.iter('testcase')):
                # a Python test node that ran no test at all (e.g. loaded nothing): a failure, not a green
                total += 1
                failed += 1
                print('suite %s in %s: ran no test' % (s.get('name'), path))
            for case in s.iter('testcase'):
                total += 1
                if case.find('failure') is not None or case.find('error') is not None:
                    failed += 1
                    case_failures += 1
                elif case.find('skipped') is not None:
                    skipped += 1
            # A suite that broke before its cases ran (e.g. in setUpClass) reports
            # errors without test cases: count them, or a dead suite looks green.
            declared = int(s.get('errors', 0) or 0) + int(s.get('failures', 0) or 0)
            if declared > case_failures:
                extra = declared - case_failures
                total += extra
                failed += extra
                print('suite %s in %s: %d error(s) outside its test cases' % (s.get('name'), path, extra))
    return total, failed, skipped


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('root', nargs='?', default='build/coopdrive/test_results', help='the folder of JUnit XML files')
    total, failed, skipped = count(ap.parse_args(argv).root)
    print('tests run: %d' % total)
    print('%d passed, %d failed, %d skipped' % (total - failed - skipped, failed, skipped))
    return 1 if failed or total == 0 else 0


if __name__ == '__main__':
    sys.exit(main())
