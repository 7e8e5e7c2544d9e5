#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| polybound_fuzz::parse_number(data));
