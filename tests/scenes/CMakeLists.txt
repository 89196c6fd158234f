set(TEST_TARGET hfpd)
deal_ii_pickup_tests()
