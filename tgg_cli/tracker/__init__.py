"""tgg tracker."""
