"""Fuzzes the input parser and the Python constructors with atheris
(coverage-guided, on the installed wheel). Any exception other than our own
InputError / InputTypeError / SolverError, or a Rust panic, is a crash: the
input is saved under fuzz/regressions/ and replayed by
tests/test_fuzz_regressions.py.

    python fuzz/fuzz_inputs.py -max_total_time=60 fuzz/corpus
"""

import sys

import atheris

with atheris.instrument_imports():
    import rotormodes as rm

OURS = (rm.InputError, rm.InputTypeError, rm.SolverError)


def one_input(data: bytes) -> None:
    fdp = atheris.FuzzedDataProvider(data)
    choice = fdp.ConsumeIntInRange(0, 2)
    try:
        if choice == 0:
            text = fdp.ConsumeUnicodeNoSurrogates(4096)
            rotor = rm.Rotor.from_toml(text)
            rotor.modes(rpm=min(abs(rotor.operating["rpm"]), 1e4))
        elif choice == 1:
            vals = [fdp.ConsumeRegularFloat() for _ in range(8)]
            modes = tuple(fdp.ConsumeIntInRange(-1, 6) for _ in range(3))
            blade = rm.Blade.uniform(
                radius=vals[0],
                attachment=vals[1],
                mass=vals[2],
                i_yy=vals[3],
                i_zz=vals[4],
                ei_flap=vals[5],
                ei_lag=vals[6],
                gj=vals[7],
                modes=modes,
            )
            rm.Rotor(blade).modes(rpm=abs(fdp.ConsumeRegularFloat()) % 1e4)
        else:
            vals = [fdp.ConsumeRegularFloat() for _ in range(9)]
            r = (
                rm.Retention()
                .point(at=vals[0:3], direction=vals[3:6], k=vals[6], c=abs(vals[7]))
                .pitch_link(k_c=vals[8], e_theta=0.17, delta3_deg=fdp.ConsumeRegularFloat())
            )
            rm.paper.case("II").with_retention(r).modes(rpm=286.0)
    except OURS:
        pass


if __name__ == "__main__":
    atheris.Setup(sys.argv, one_input)
    atheris.Fuzz()
