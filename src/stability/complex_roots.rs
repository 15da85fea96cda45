//! Complex eigenvalue pairs past a coalescence.
