#![allow(dead_code)]
pub mod beck;
pub mod closed_form;
pub mod engine;
pub mod segments;
