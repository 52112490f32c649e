# windpitch's DISCON library with MNACC on NREL's 5 MW turbine: the file for
# OpenFAST's NREL-5MW case (docs/discon.md). In ServoDyn: PCMode = 5,
# VSContrl = 5, DLL_FileName the library, DLL_InFile this file, DLL_DT 0.01
# (an integer multiple of the case's DT: DT = 0.005).
law: mnacc
law_file: ../controller/nrel_5mw/mnacc.yaml
turbine: ../turbine/nrel_5mw.yaml
signals_csv: true                        # the law's signals to OUTNAME.windpitch.csv
