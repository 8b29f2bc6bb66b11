"""ParaView's XML reader reads a .vtu with appended data, as VTK writes it by default, once
scripts/pvbatch has expat's reparse deferral off (paraview/expat/): bookworm's expat
2.5.0-1+deb12u2 otherwise fails on it. Usage: pvbatch test_reads_appended_data.py OUTDIR"""
import os
import sys

from paraview import simple

path = os.path.join(sys.argv[1] if len(sys.argv) > 1 else ".", "appended.vtu")
grid = simple.AppendDatasets(Input=simple.Wavelet(WholeExtent=[0, 20, 0, 20, 0, 20]))
simple.SaveData(path, proxy=grid, DataMode="Appended", EncodeAppendedData=1, CompressorType="ZLib")
with open(path, "rb") as written:
    if b"<AppendedData" not in written.read(4096):
        raise AssertionError("test_reads_appended_data: %s has no appended data" % path)
reader = simple.XMLUnstructuredGridReader(FileName=[path])
reader.UpdatePipeline()
cells = reader.GetDataInformation().GetNumberOfCells()
if cells != 20 ** 3:
    raise AssertionError("test_reads_appended_data: read %d cells of %s, wrote %d" % (cells, path, 20 ** 3))
