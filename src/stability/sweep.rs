//! Frequency–thrust curves on an exact rational grid.
