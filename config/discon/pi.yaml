# windpitch's DISCON library (libwindpitch_discon.so) with the pi law on
# the 4.8 MW benchmark turbine. In ServoDyn: PCMode = 5, DLL_FileName the
# library, DLL_InFile this file, DLL_DT 0.01 (docs/discon.md).
law: pi
law_file: ../controller/pi.yaml      # the law's parameters
turbine: ../turbine/benchmark_4p8mw.yaml  # the turbine the law is told of
signals_csv: false                        # true: the law's signals to OUTNAME.windpitch.csv
