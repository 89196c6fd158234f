set(TEST_TARGET hfpd)
deal_ii_pickup_tests()
hfpd_lock_test_variants()
