#![allow(dead_code)]
pub mod closed_form;
pub mod engine;
