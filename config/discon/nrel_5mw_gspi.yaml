# windpitch's DISCON library with the gain-scheduled PI on NREL's 5 MW
# turbine, tuned as ROSCO is for it: the file for OpenFAST's NREL-5MW case
# (docs/discon.md). In ServoDyn: PCMode = 5, VSContrl = 5, DLL_FileName the
# library, DLL_InFile this file, DLL_DT 0.01 (with the case's DT = 0.005).
law: gspi
law_file: ../controller/nrel_5mw/gspi.yaml
turbine: ../turbine/nrel_5mw.yaml
signals_csv: true
