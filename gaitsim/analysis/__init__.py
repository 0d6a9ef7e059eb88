"""Analysis of recorded episodes: events, strides, lags, gait names, tilts, the 3x3 table.

Works on HDF5 traces alone; no physics engine needed.
"""
from gaitsim.analysis.gaits import GAIT_TABLE, GAITS, gait_name, strides
from gaitsim.analysis.summary import classify_file, gait_timeline, summarize

__all__ = ["GAIT_TABLE", "GAITS", "gait_name", "strides", "classify_file", "gait_timeline", "summarize"]
