# Read by CTest after the discovered tests (TEST_INCLUDE_FILES, tests/CMakeLists.txt).
# With -j2, ctest starts the costliest tests first; on a fresh build it has no
# timings of its own yet (Testing/Temporary/CTestCostData.txt), so without
# these a 30 s test can start last and run alone at the end. The figures are
# seconds from a CI-build run; only the order matters, and a test missing here
# (renamed, or not built) is ignored.
set_tests_properties(
  EvolveQuality.TheChampionBeatsDaintywalkerAndScoresMoreAgainstTheFourteen
  PROPERTIES COST 30)
set_tests_properties(LeagueCrash.AKilledServerResumesTheSeasonAndPlaysNoFixtureTwice PROPERTIES COST 20)
set_tests_properties(LeagueTest.ASeasonOfSixRunsToCompletionWithTheRightFixturesAndStandings
  PROPERTIES COST 17)
set_tests_properties(LiveTest.SlowAndStalledViewersNeitherSlowTheBoutNorOthers PROPERTIES COST 13)
set_tests_properties(LiveTest.TheTvShowsOneBoutAfterAnother PROPERTIES COST 13)
set_tests_properties(LeagueCli.CreateEnterAndShowStandingsAndFixtures PROPERTIES COST 10)
set_tests_properties(Arena.AnIndependentRecountFindsNoTunnelling PROPERTIES COST 7)
set_tests_properties(LeagueTest.ARecurringLeagueOpensItsNextSeasonWithTheSameEntries PROPERTIES COST 6)
