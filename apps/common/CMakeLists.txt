#Helpers several apps share(not installed).
add_library(marlo_app_common STATIC gnuplot_figure.cc progress_bar.cc)
    target_include_directories(marlo_app_common PUBLIC "${PROJECT_SOURCE_DIR}")
        marlo_warnings(marlo_app_common)
