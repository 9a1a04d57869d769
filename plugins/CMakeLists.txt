# Example plugin (see README.md): a module loaded at run time with loadPlugin() / --plugin.
add_library(ompl_portfolio_extra_planners MODULE extra_planners/ExtraPlanners.cpp)
target_compile_options(ompl_portfolio_extra_planners PRIVATE ${OMPL_PORTFOLIO_WARNINGS})
target_link_libraries(ompl_portfolio_extra_planners PRIVATE ompl_portfolio)
install(TARGETS ompl_portfolio_extra_planners LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ompl_portfolio/plugins)
