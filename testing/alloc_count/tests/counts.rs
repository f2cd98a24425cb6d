//! The counter the no-allocation tests rely on counts: a zero there means no allocation, not a
//! counter that is not installed or not switched on.

#[global_allocator]
static GLOBAL: alloc_count::Counting = alloc_count::Counting;

#[test]
fn allocations_inside_are_counted_and_none_outside() {
    let (n, mut v) = alloc_count::allocations_during(|| Vec::<u64>::with_capacity(4));
    assert_eq!(n, 1, "one allocation");
    // growing past the capacity reallocates: counted as well
    let (n, ()) = alloc_count::allocations_during(|| v.extend(0..64));
    assert!(n >= 1, "{n} reallocations");
    let (n, len) = alloc_count::allocations_during(|| v.len());
    assert_eq!((n, len), (0, 64));
    // outside a count nothing is added to the next one
    let _ = std::hint::black_box(vec![0u8; 100]);
    let (n, ()) = alloc_count::allocations_during(|| ());
    assert_eq!(n, 0);
}
