set(TEST_LIBRARIES hfpd_lib)
deal_ii_pickup_tests()
hfpd_lock_test_variants()
